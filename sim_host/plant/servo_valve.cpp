#include "plant/servo_valve.hpp"

#include <algorithm>
#include <cmath>

#include "plant/aircraft_params.hpp"

namespace sim {

ServoValve::ServoValve() : omega0_(params::kValveOmega0_rad_s) {}

void ServoValve::set_step(double h_s) {
    if (h_s != h_s_) {
        h_s_ = h_s;
        update_matrix();
    }
}

void ServoValve::set_fault(Mode mode, double slow_factor) {
    mode_ = mode;
    const double f = (mode == Mode::kSlow && slow_factor > 0.0) ? slow_factor : 1.0;
    const double w = params::kValveOmega0_rad_s / f;
    if (w != omega0_) {
        omega0_ = w;
        update_matrix();
    }
    if (mode == Mode::kStuck) {
        dp_Pa_s_ = 0.0;  // the spool is frozen: pressure holds
    }
}

void ServoValve::update_matrix() {
    // Eq. 11, p'' = w0^2 (u - p) - 2 xi w0 p'. Underdamped (xi = 0.6) closed form of e^(A h):
    // e^(-s h) [[cos + s/wd sin, sin/wd], [-w0^2/wd sin, cos - s/wd sin]], s = xi w0, wd = w0 sqrt(1 - xi^2).
    const double xi = params::kValveDamping;
    const double s = xi * omega0_;
    const double wd = omega0_ * std::sqrt(1.0 - xi * xi);
    const double e = std::exp(-s * h_s_);
    const double c = std::cos(wd * h_s_);
    const double sn = std::sin(wd * h_s_);
    phi_[0][0] = e * (c + s / wd * sn);
    phi_[0][1] = e * sn / wd;
    phi_[1][0] = -e * omega0_ * omega0_ / wd * sn;
    phi_[1][1] = e * (c - s / wd * sn);
}

void ServoValve::step() {
    if (mode_ == Mode::kStuck) {
        p_Pa_ = std::min(p_Pa_, supply_Pa_);  // a frozen spool still vents when its supply is shut off
        return;
    }
    // Deviation from the equilibrium (p = u, p' = 0) decays with e^(A h): x+ = Phi (x - x_eq) + x_eq.
    const double dp = p_Pa_ - cmd_Pa_;
    double p = phi_[0][0] * dp + phi_[0][1] * dp_Pa_s_ + cmd_Pa_;
    double v = phi_[1][0] * dp + phi_[1][1] * dp_Pa_s_;
    if (p >= supply_Pa_) {  // supply pressure limit
        p = supply_Pa_;
        v = std::min(v, 0.0);
    } else if (p <= params::kPressureMin_Pa) {  // return pressure limit
        p = params::kPressureMin_Pa;
        v = std::max(v, 0.0);
    }
    p_Pa_ = p;
    dp_Pa_s_ = v;
}

}  // namespace sim
