#pragma once
/// Exact solution of the 1D shallow-water dam break on a flat, frictionless bed: Stoker's wet-bed
/// Riemann problem (J. J. Stoker 1957, "Water Waves", Interscience, ch. 10) and, when the
/// downstream bed is dry, Ritter's solution (A. Ritter 1892, "Die Fortpflanzung der
/// Wasserwellen", Z. Vereines Deutscher Ingenieure 36(33), 947-954).
///
/// At t = 0 still water of depth h_l fills x < x0 and still water of depth h_r (0 <= h_r < h_l)
/// fills x >= x0. With c = sqrt(g h) the celerity and xi = (x - x0) / t, the solution is
/// self-similar, four states from left to right:
///   xi <= -c_l                   undisturbed upstream                 h = h_l, u = 0
///   -c_l < xi < u_m - c_m        centred rarefaction (the fan):       u = 2 (c_l + xi) / 3,
///                                                                     h = (2 c_l - xi)^2 / (9 g)
///   u_m - c_m <= xi < s          uniform middle state                 h = h_m, u = u_m
///   s <= xi                      undisturbed downstream               h = h_r, u = 0
/// The middle state lies on the fan's Riemann invariant,
///   u_m + 2 c_m = 2 c_l,                                                                   (1)
/// and is joined to the downstream water by a bore of speed s obeying Rankine-Hugoniot,
///   mass      s (h_m - h_r) = h_m u_m,                                                     (2)
///   momentum  s h_m u_m = h_m u_m^2 + g (h_m^2 - h_r^2) / 2,                               (3)
/// which with (2) give u_m = (h_m - h_r) sqrt(g (h_m + h_r) / (2 h_m h_r)) and
/// s = c_m sqrt((1 + h_m / h_r) / 2). In eta = h_m / h_l, r = h_r / h_l, (1)-(3) become one
/// equation independent of g (the exact Riemann solver's f_L + f_R = 0 of E. F. Toro 2001,
/// "Shock-Capturing Methods for Free-Surface Shallow Flows", Wiley):
///   F(eta) = 2 (sqrt(eta) - 1) + (eta - r) sqrt((eta + r) / (2 eta)) / sqrt(r) = 0,        (4)
/// F strictly increasing and concave on (r, 1), F(r) < 0 < F(1), so it has exactly one root,
/// found by Newton's method inside a bisection bracket to round-off (a few ulp of eta).
/// As h_r -> 0+, eta -> 2 sqrt(2 r) (1 - (8 r)^(1/4) + ...), u_m and s -> 2 c_l: Ritter's
/// solution (h_m = 0, u_m = s = 2 c_l: the fan reaches the dry front x0 + 2 c_l t).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sph {

/// Depth and depth-averaged velocity of a shallow-water flow at one point.
struct ShallowWaterState {
  double depth;     ///< [m]
  double velocity;  ///< [m/s], along +x
};

/// The dam-break (Stoker 1957 wet bed, Ritter 1892 dry bed) solution above, for given depths
/// [m], gravity [m/s^2] and dam position [m]. Immutable; at() is cheap (no iteration).
class ShallowWaterDamBreak {
 public:
  /// Throws std::invalid_argument unless all are finite, h_left > 0, 0 <= h_right < h_left and
  /// g > 0.
  ShallowWaterDamBreak(double h_left, double h_right, double g = 9.81, double x0 = 0)
      : h_l_(h_left), h_r_(h_right), g_(g), x0_(x0) {
    if (!(std::isfinite(h_left) && h_left > 0))
      fail("h_left = " + text(h_left) + " m must be finite and > 0");
    if (!(std::isfinite(h_right) && h_right >= 0 && h_right < h_left))
      fail("h_right = " + text(h_right) + " m must be finite and in [0, h_left) = [0, " +
           text(h_left) + ") m");
    if (!(std::isfinite(g) && g > 0)) fail("g = " + text(g) + " m/s^2 must be finite and > 0");
    if (!std::isfinite(x0)) fail("x0 = " + text(x0) + " m must be finite");
    c_l_ = std::sqrt(g_) * std::sqrt(h_l_);  // not sqrt(g h): no under/overflow
    if (h_r_ > 0) {
      const double eta = middle_depth_ratio(h_r_ / h_l_);
      h_m_ = eta * h_l_;
      c_m_ = c_l_ * std::sqrt(eta);
      u_m_ = 2 * (c_l_ - c_m_);                      // (1)
      s_ = c_m_ * std::sqrt((1 + h_m_ / h_r_) / 2);  // (2)-(3), no cancellation
    } else {                                         // Ritter: dry front at 2 c_l
      h_m_ = 0;
      c_m_ = 0;
      u_m_ = 2 * c_l_;
      s_ = 2 * c_l_;
    }
  }

  /// Depth and velocity at x [m], time t [s] after the dam vanished. For t <= 0 the initial
  /// state (h_l for x < x0, h_r for x >= x0); on a dry bed (depth 0) the velocity is 0. NaN in
  /// x or t (or x and t both infinite) gives NaN; t = +inf gives the state at x0 for finite x.
  ShallowWaterState at(double x, double t) const noexcept {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    if (std::isnan(x) || std::isnan(t)) return {nan, nan};
    if (t <= 0) return x < x0_ ? ShallowWaterState{h_l_, 0} : ShallowWaterState{h_r_, 0};
    const double xi = (x - x0_) / t;  // [m/s]
    if (std::isnan(xi)) return {nan, nan};
    if (xi <= -c_l_) return {h_l_, 0};
    if (xi < rarefaction_tail_speed()) {
      const double c = (2 * c_l_ - xi) / 3;
      return {c * c / g_, 2 * (c_l_ + xi) / 3};
    }
    if (xi < s_) return {h_m_, u_m_};
    return {h_r_, 0};
  }

  double middle_depth() const noexcept { return h_m_; }     ///< h_m [m]; 0 on a dry bed
  double middle_velocity() const noexcept { return u_m_; }  ///< u_m [m/s]; 2 c_l on a dry bed
  /// [m/s] speed of the downstream front: the bore s for h_r > 0; Ritter's dry front 2 c_l for
  /// h_r = 0 (the limit of s as h_r -> 0+, so no special case for the caller).
  double shock_speed() const noexcept { return s_; }
  double rarefaction_head_speed() const noexcept { return -c_l_; }  ///< -c_l [m/s]
  /// u_m - c_m = 2 c_l - 3 c_m [m/s]; > 0 (the fan covers x0, depth 4 h_l / 9 there) for small
  /// h_r; 2 c_l (the front) on a dry bed.
  double rarefaction_tail_speed() const noexcept { return u_m_ - c_m_; }

 private:
  [[noreturn]] static void fail(const std::string& what) {
    throw std::invalid_argument("ShallowWaterDamBreak: " + what);
  }
  static std::string text(double v) {  // shortest round-trip form, e.g. 1e-09, -0.5, inf
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, res.ptr);
  }

  /// The root eta = h_m / h_l of (4) for 0 < r = h_r / h_l < 1. Newton from the smaller of the
  /// two-rarefaction guess ((1 + sqrt r) / 2)^2 and the small-r asymptote 2 sqrt(2 r), any step
  /// leaving the bracket (lo, hi) replaced by bisection (geometric while the bracket spans more
  /// than a factor 2, as eta ~ sqrt(r) can be tiny). Stops when a Newton step or the bracket is
  /// within 2 ulp of eta.
  static double middle_depth_ratio(double r) noexcept {
    constexpr double eps = std::numeric_limits<double>::epsilon();
    const double sr = std::sqrt(r);
    double lo = r, hi = 1;  // F(lo) < 0 < F(hi)
    double eta = std::min(0.25 * (1 + sr) * (1 + sr), 2 * std::sqrt(2.0) * sr);
    for (int it = 0; it < 400; ++it) {
      const double se = std::sqrt(eta);
      const double q = std::sqrt((eta + r) / (2 * eta));
      const double f = 2 * (se - 1) + (eta - r) * q / sr;
      if (f == 0) return eta;
      (f < 0 ? lo : hi) = eta;
      // F' = 1/sqrt(eta) + (2 + r/eta + (r/eta)^2) / (4 q sqrt(r)) > 0, no under/overflow
      const double k = r / eta;
      const double df = 1 / se + (2 + k + k * k) / (4 * q * sr);
      const double step = f / df;
      if (std::abs(step) <= 2 * eps * eta) return eta - step;
      double next = eta - step;
      if (!(next > lo && next < hi))
        next = hi > 2 * lo ? std::sqrt(lo) * std::sqrt(hi) : (lo + hi) / 2;
      if (hi - lo <= 2 * eps * hi) return next;
      eta = next;
    }
    return eta;
  }

  double h_l_, h_r_, g_, x0_;  // [m], [m], [m/s^2], [m]
  double c_l_ = 0, c_m_ = 0;   // celerities sqrt(g h) [m/s]
  double h_m_ = 0, u_m_ = 0;   // middle state [m], [m/s]
  double s_ = 0;               // downstream front speed [m/s]
};

}  // namespace sph
