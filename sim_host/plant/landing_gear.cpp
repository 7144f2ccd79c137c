#include "plant/landing_gear.hpp"

#include <algorithm>
#include <cmath>

#include "plant/aircraft_params.hpp"

namespace sim {

namespace {
constexpr double kBottomingStiffness_Npm = 50.0e6;  // [est] metal-to-metal stop, 50x the strut stiffness

// x^1.25 = x sqrt(sqrt(x)): the polytropic law without pow() in the hot path.
double pow_polytropic(double x) { return x * std::sqrt(std::sqrt(x)); }
static_assert(params::kPolytropicExponent == 1.25, "pow_polytropic assumes n = 1.25");
}  // namespace

AirSpring AirSpring::from_static_point(double static_load_N, double static_stroke_m, double static_stiffness_Npm) {
    const double n = params::kPolytropicExponent;
    const double gap = n * static_load_N / static_stiffness_Npm;  // L - s_st from k = n F / (L - s)
    const double length = static_stroke_m + gap;
    return AirSpring{static_load_N / pow_polytropic(length / gap), length};
}

double AirSpring::force_N(double stroke_m) const {
    return preload_N * pow_polytropic(length_m / (length_m - stroke_m));
}

double AirSpring::stiffness_Npm(double stroke_m) const {
    return params::kPolytropicExponent * force_N(stroke_m) / (length_m - stroke_m);
}

double AirSpring::stroke_for_force_m(double force_N) const {
    if (force_N <= preload_N) {
        return 0.0;
    }
    return length_m * (1.0 - std::pow(preload_N / force_N, 1.0 / params::kPolytropicExponent));
}

GearForce gear_force(const GearParams& g, double compression_m, double stroke_m) {
    const double deflection = compression_m - stroke_m;
    const double tyre_force = g.tyres * g.tyre_k_Npm * std::max(deflection, 0.0);
    double strut_static = g.spring.force_N(stroke_m);
    if (stroke_m > g.max_stroke_m) {
        strut_static += kBottomingStiffness_Npm * (stroke_m - g.max_stroke_m);
    }
    double rate = (tyre_force - strut_static) / g.damping_Nspm;  // series node: c ds/dt = F_tyre - F_air
    if (stroke_m <= 0.0 && rate < 0.0) {
        rate = 0.0;  // topped out: the extension stop carries the difference
    }
    return GearForce{deflection, tyre_force, rate};
}

double static_stroke_m(const GearParams& g, double compression_m) {
    // F_air(s) = K (c - s), K = tyres k_t: monotone in s, Newton from the tyre-only side.
    const double k = g.tyres * g.tyre_k_Npm;
    if (k * compression_m <= g.spring.preload_N) {
        return 0.0;
    }
    double s = std::min(compression_m, g.max_stroke_m) * 0.5;
    for (int i = 0; i < 50; ++i) {
        const double r = g.spring.force_N(s) - k * (compression_m - s);
        const double dr = g.spring.stiffness_Npm(s) + k;
        const double ds = r / dr;
        s = std::clamp(s - ds, 0.0, std::min(compression_m, 0.999 * g.spring.length_m));
        if (std::fabs(ds) < 1e-13) {
            break;
        }
    }
    return s;
}

}  // namespace sim
