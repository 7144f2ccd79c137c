#include "link_frame.hpp"

#include <cstring>

namespace hal {
namespace link {
namespace {

// Reflected CRC-32 (poly 0x04C11DB7), table built at compile time.
struct CrcTable {
    uint32_t v[256];
};

constexpr CrcTable make_crc_table() {
    CrcTable t{};
    for (uint32_t i = 0U; i < 256U; ++i) {
        uint32_t c = i;
        for (uint32_t k = 0U; k < 8U; ++k) {
            c = ((c & 1U) != 0U) ? (0xEDB88320U ^ (c >> 1U)) : (c >> 1U);
        }
        t.v[i] = c;
    }
    return t;
}

constexpr CrcTable kCrcTable = make_crc_table();

// Sequential little-endian writer/reader over a fixed buffer; bounds are guaranteed by the fixed frame sizes.
class Writer {
public:
    explicit Writer(uint8_t* p) : p_(p) {}
    void u8(const uint8_t v) {
        p_[n_] = v;
        ++n_;
    }
    void u16(const uint16_t v) {
        u8(static_cast<uint8_t>(v & 0xFFU));
        u8(static_cast<uint8_t>(v >> 8U));
    }
    void u32(const uint32_t v) {
        for (uint32_t s = 0U; s < 32U; s += 8U) {
            u8(static_cast<uint8_t>((v >> s) & 0xFFU));
        }
    }
    void f32(const float v) {
        uint32_t bits = 0U;
        static_assert(sizeof(bits) == sizeof(v), "float must be IEEE-754 binary32");
        std::memcpy(&bits, &v, sizeof(bits));
        u32(bits);
    }
    // A firmware Real travels as binary32 (the fixed-point build converts by integer code, common/real.hpp).
    void real(const bcu::Real v) { f32(bcu::real_to_hal(v)); }
    size_t size() const { return n_; }

private:
    uint8_t* p_;
    size_t n_ = 0U;
};

class Reader {
public:
    explicit Reader(const uint8_t* p) : p_(p) {}
    uint8_t u8() {
        const uint8_t v = p_[n_];
        ++n_;
        return v;
    }
    uint16_t u16() {
        const uint16_t lo = u8();
        const uint16_t hi = u8();
        return static_cast<uint16_t>(lo | static_cast<uint16_t>(hi << 8U));
    }
    uint32_t u32() {
        uint32_t v = 0U;
        for (uint32_t s = 0U; s < 32U; s += 8U) {
            v |= static_cast<uint32_t>(u8()) << s;
        }
        return v;
    }
    float f32() {
        const uint32_t bits = u32();
        float v = 0.0f;
        std::memcpy(&v, &bits, sizeof(v));
        return v;
    }
    bcu::Real real() { return bcu::real_from_hal(f32()); }
    // Discretes travel as 0/1 bytes; anything else marks the frame as corrupt.
    bool flag(bool& ok) {
        const uint8_t b = u8();
        ok = ok && (b <= 1U);
        return b == 1U;
    }

private:
    const uint8_t* p_;
    size_t n_ = 0U;
};

void put_header(Writer& w, const uint32_t magic, const uint32_t seq, const size_t payload) {
    w.u32(magic);
    w.u32(seq);
    w.u16(static_cast<uint16_t>(payload));
    w.u16(0U);
}

void put_crc(uint8_t* frame, const size_t body_bytes) {
    Writer w(&frame[body_bytes]);
    w.u32(crc32(frame, body_bytes));
}

// Checks magic, length and CRC of a frame of total size frame_bytes; returns the reader positioned at the payload.
DecodeStatus check_frame(const uint8_t* frame, const uint32_t magic, const size_t payload, uint32_t& seq) {
    Reader r(frame);
    if (r.u32() != magic) {
        return DecodeStatus::kBadMagic;
    }
    seq = r.u32();
    if ((r.u16() != payload) || (r.u16() != 0U)) {
        return DecodeStatus::kBadLength;
    }
    const size_t body = kHeaderBytes + payload;
    Reader c(&frame[body]);
    return (c.u32() == crc32(frame, body)) ? DecodeStatus::kOk : DecodeStatus::kBadCrc;
}

}  // namespace

uint32_t crc32(const uint8_t* data, const size_t len) {
    uint32_t c = 0xFFFFFFFFU;
    for (size_t i = 0U; i < len; ++i) {
        c = kCrcTable.v[(c ^ data[i]) & 0xFFU] ^ (c >> 8U);
    }
    return c ^ 0xFFFFFFFFU;
}

void encode_sensor(const uint32_t seq, const SensorFrame& in, uint8_t* out) {
    Writer w(out);
    put_header(w, kSensorMagic, seq, kSensorPayloadBytes);
    w.u32(in.tick);
    w.u32(in.timer_us);
    w.u32(in.last_tick_cycles);
    for (const ToothCapture& c : in.wheel) {
        w.u32(c.edge_count);
        w.u32(c.last_edge_time_us);
    }
    for (const float p : in.pressure_Pa) {
        w.f32(p);
    }
    w.f32(in.pilot.pedal_left_01);
    w.f32(in.pilot.pedal_right_01);
    w.u8(static_cast<uint8_t>(in.pilot.autobrake));
    w.u8(in.discretes.weight_on_wheels ? 1U : 0U);
    w.u8(in.discretes.brake_enable ? 1U : 0U);
    w.u8(in.discretes.program_pins_wheels);
    w.f32(in.discretes.gross_weight_kg);
    w.u8(in.hydraulics.alternate_installed ? 1U : 0U);
    w.f32(in.hydraulics.normal_supply_Pa);
    w.f32(in.hydraulics.alternate_supply_Pa);
    w.f32(in.hydraulics.accumulator_Pa);
    for (const float p : in.hydraulics.alt_pressure_Pa) {
        w.f32(p);
    }
    w.u8(in.inertial.installed ? 1U : 0U);
    w.u8(in.inertial.valid ? 1U : 0U);
    w.f32(in.inertial.along_accel_mps2);
    w.u8(in.reverser.installed ? 1U : 0U);
    w.u8(in.reverser.valid ? 1U : 0U);
    w.u8(in.reverser.deployed ? 1U : 0U);
    w.f32(in.reverser.reverse_thrust_N);
    put_crc(out, w.size());
}

DecodeStatus decode_sensor(const uint8_t* frame, uint32_t& seq, SensorFrame& in) {
    uint32_t s = 0U;
    const DecodeStatus st = check_frame(frame, kSensorMagic, kSensorPayloadBytes, s);
    if (st != DecodeStatus::kOk) {
        return st;
    }
    Reader r(&frame[kHeaderBytes]);
    SensorFrame f{};
    f.tick = r.u32();
    f.timer_us = r.u32();
    f.last_tick_cycles = r.u32();
    for (ToothCapture& c : f.wheel) {
        c.edge_count = r.u32();
        c.last_edge_time_us = r.u32();
    }
    for (float& p : f.pressure_Pa) {
        p = r.f32();
    }
    f.pilot.pedal_left_01 = r.f32();
    f.pilot.pedal_right_01 = r.f32();
    const uint8_t ab = r.u8();
    bool ok = ab <= static_cast<uint8_t>(AutobrakeSelector::kRto);
    f.pilot.autobrake = ok ? static_cast<AutobrakeSelector>(ab) : AutobrakeSelector::kOff;
    f.discretes.weight_on_wheels = r.flag(ok);
    f.discretes.brake_enable = r.flag(ok);
    f.discretes.program_pins_wheels = r.u8();
    ok = ok && (f.discretes.program_pins_wheels <= kWheelChannels);
    f.discretes.gross_weight_kg = r.f32();
    f.hydraulics.alternate_installed = r.flag(ok);
    f.hydraulics.normal_supply_Pa = r.f32();
    f.hydraulics.alternate_supply_Pa = r.f32();
    f.hydraulics.accumulator_Pa = r.f32();
    for (float& p : f.hydraulics.alt_pressure_Pa) {
        p = r.f32();
    }
    f.inertial.installed = r.flag(ok);
    f.inertial.valid = r.flag(ok);
    f.inertial.along_accel_mps2 = r.f32();
    f.reverser.installed = r.flag(ok);
    f.reverser.valid = r.flag(ok);
    f.reverser.deployed = r.flag(ok);
    f.reverser.reverse_thrust_N = r.f32();
    if (!ok) {
        return DecodeStatus::kBadField;
    }
    seq = s;
    in = f;
    return DecodeStatus::kOk;
}

void encode_output(const uint32_t seq, const bcu::BcuOutput& out_rec, const LinkCounters& counters, uint8_t* out) {
    Writer w(out);
    put_header(w, kOutputMagic, seq, kOutputPayloadBytes);
    for (const bcu::Real v : out_rec.valve_cmd_Pa) {
        w.real(v);
    }
    for (const bcu::WheelDiag& d : out_rec.wheel) {
        w.real(d.omega_meas_rad_s);
        w.real(d.omega_hat_rad_s);
        w.real(d.psi_hat_Nm);
        w.real(d.slip_hat);
        w.real(d.slip_setpoint);
        w.real(d.torque_cmd_Nm);
        w.u8(static_cast<uint8_t>(d.law));
        w.u8(d.mode);
        w.u8(d.faults);
    }
    w.real(out_rec.v_hat_mps);
    w.real(out_rec.drag_over_mass_1_m);
    w.u32(out_rec.alerts);
    w.u32(out_rec.faults);
    w.u8(out_rec.mode);
    w.u8(out_rec.autobrake_state);
    w.real(out_rec.v_ref_mps);
    w.u32(out_rec.overruns);
    w.u8(out_rec.hydraulics.normal_shutoff ? 1U : 0U);
    for (const bcu::Real v : out_rec.hydraulics.alt_valve_cmd_Pa) {
        w.real(v);
    }
    w.u8(out_rec.hydraulics.faults);
    w.u8(out_rec.inertial_state);
    w.u32(counters.frames_good);
    w.u32(counters.crc_errors);
    w.u32(counters.seq_errors);
    w.u32(counters.substituted);
    w.u32(counters.last_status);
    put_crc(out, w.size());
}

DecodeStatus decode_output(const uint8_t* frame, uint32_t& seq, bcu::BcuOutput& out_rec, LinkCounters& counters) {
    uint32_t s = 0U;
    const DecodeStatus st = check_frame(frame, kOutputMagic, kOutputPayloadBytes, s);
    if (st != DecodeStatus::kOk) {
        return st;
    }
    Reader r(&frame[kHeaderBytes]);
    bcu::BcuOutput o{};
    bool ok = true;
    for (bcu::Real& v : o.valve_cmd_Pa) {
        v = r.real();
    }
    for (bcu::WheelDiag& d : o.wheel) {
        d.omega_meas_rad_s = r.real();
        d.omega_hat_rad_s = r.real();
        d.psi_hat_Nm = r.real();
        d.slip_hat = r.real();
        d.slip_setpoint = r.real();
        d.torque_cmd_Nm = r.real();
        const uint8_t law = r.u8();
        ok = ok && (law <= static_cast<uint8_t>(bcu::ActiveLaw::kBaseline));
        d.law = ok ? static_cast<bcu::ActiveLaw>(law) : bcu::ActiveLaw::kOff;
        d.mode = r.u8();
        d.faults = r.u8();
    }
    o.v_hat_mps = r.real();
    o.drag_over_mass_1_m = r.real();
    o.alerts = r.u32();
    o.faults = r.u32();
    o.mode = r.u8();
    o.autobrake_state = r.u8();
    o.v_ref_mps = r.real();
    o.overruns = r.u32();
    o.hydraulics.normal_shutoff = r.flag(ok);
    for (bcu::Real& v : o.hydraulics.alt_valve_cmd_Pa) {
        v = r.real();
    }
    o.hydraulics.faults = r.u8();
    o.inertial_state = r.u8();
    LinkCounters c{};
    c.frames_good = r.u32();
    c.crc_errors = r.u32();
    c.seq_errors = r.u32();
    c.substituted = r.u32();
    c.last_status = r.u32();
    if (!ok) {
        return DecodeStatus::kBadField;
    }
    seq = s;
    out_rec = o;
    counters = c;
    return DecodeStatus::kOk;
}

Framer::Framer(const uint32_t magic, const size_t frame_bytes)
    : buf_{}, magic_(magic), frame_bytes_((frame_bytes <= kMaxFrameBytes) ? frame_bytes : kMaxFrameBytes),
      fill_(0U), skipped_(0U) {}

bool Framer::push(const uint8_t byte) {
    if (fill_ >= frame_bytes_) {
        fill_ = 0U;  // the previous frame was handed out: start the next one
    }
    if (fill_ < 4U) {
        // Still matching the magic word, byte by byte (little-endian).
        const uint8_t want = static_cast<uint8_t>((magic_ >> (8U * fill_)) & 0xFFU);
        if (byte != want) {
            skipped_ += static_cast<uint32_t>(fill_) + 1U;
            fill_ = 0U;
            const uint8_t first = static_cast<uint8_t>(magic_ & 0xFFU);
            if (byte == first) {
                skipped_ -= 1U;
                buf_[0] = byte;
                fill_ = 1U;
            }
            return false;
        }
    }
    buf_[fill_] = byte;
    ++fill_;
    return fill_ == frame_bytes_;
}

}  // namespace link
}  // namespace hal
