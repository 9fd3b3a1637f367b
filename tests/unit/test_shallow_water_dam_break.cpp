// The shallow-water dam break (sph/diag/shallow_water_dam_break.hpp): Ritter's dry-bed profile,
// the middle state against the Riemann invariant and the Rankine-Hugoniot conditions, mass
// conservation by quadrature, continuity at the fan's edges, the limit h_r -> 0+ with its
// asymptotic rate, h_m from an independent bisection of the celerity polynomial, the
// classical 0.138 threshold, similarity, robustness over 1e-300 <= h_r / h_l < 1, bad input.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <sph/diag/shallow_water_dam_break.hpp>
#include <stdexcept>
#include <vector>

using namespace sph;

namespace {

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
constexpr double infinity = std::numeric_limits<double>::infinity();

/// Ritter (1892) on a dry bed at xi = (x - x0) / t [m/s]: still water, the parabolic fan
/// h = (2 c_l - xi)^2 / (9 g), u = 2 (c_l + xi) / 3 for -c_l < xi < 2 c_l, then dry.
ShallowWaterState ritter(double xi, double h_l, double g) {
  const double c_l = std::sqrt(g * h_l);
  if (xi <= -c_l) return {h_l, 0};
  if (xi >= 2 * c_l) return {0, 0};
  return {(2 * c_l - xi) * (2 * c_l - xi) / (9 * g), 2 * (c_l + xi) / 3};
}

/// Plain bisection of f, f(lo) < 0 < f(hi), until the midpoint is no longer representable
/// strictly inside the bracket (the root to one ulp of its argument).
template <class F>
double bisect(F f, double lo, double hi) {
  for (int i = 0; i < 2000; ++i) {
    const double mid = (lo + hi) / 2;
    if (!(mid > lo && mid < hi)) break;
    (f(mid) < 0 ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

/// Middle celerity c_m / c_l for r = h_r / h_l, independently of the header's equation (4) and
/// its Newton iteration: squaring the bore relation u_m = (h_m - h_r) sqrt(g (h_m + h_r) /
/// (2 h_m h_r)), multiplying by 2 g^2 h_m h_r and putting u_m = 2 (c_l - c_m) gives Stoker's
/// condition as a polynomial in the celerity,
///   P(c) = (c^2 - c_r^2)^2 (c^2 + c_r^2) - 8 c_r^2 c^2 (c_l - c)^2 = 0,
/// with P(c_r) < 0 < P(c_l) and one root in (c_r, c_l) (the squared-away branch has c > c_l).
double celerity_polynomial_root(double r) {
  const double cr2 = r;  // (c_r / c_l)^2
  return bisect(
      [cr2](double c) {
        const double c2 = c * c;
        return (c2 - cr2) * (c2 - cr2) * (c2 + cr2) - 8 * cr2 * c2 * (1 - c) * (1 - c);
      },
      std::sqrt(r), 1.0);
}

/// Trapezoid integral of the depth [m^2] over [a, b] at time t with n intervals.
double volume(const ShallowWaterDamBreak& d, double a, double b, double t, int n) {
  const double dx = (b - a) / n;
  double sum = (d.at(a, t).depth + d.at(b, t).depth) / 2;
  for (int k = 1; k < n; ++k) sum += d.at(a + k * dx, t).depth;
  return sum * dx;
}

}  // namespace

TEST_CASE("Ritter dry bed: parabolic fan, 4 h_l / 9 and 2 c_l / 3 at the dam, front at 2 c_l",
          "[diag][shallow_water]") {
  struct Case {
    double h_l, g, x0;
  };
  for (const Case k : {Case{1, 9.81, 0}, Case{0.3, 1.62, 2.5}}) {
    CAPTURE(k.h_l, k.g, k.x0);
    const ShallowWaterDamBreak d(k.h_l, 0, k.g, k.x0);
    const double c_l = std::sqrt(k.g * k.h_l);
    CHECK(d.middle_depth() == 0);
    CHECK(d.middle_velocity() == Approx(2 * c_l).epsilon(1e-15));
    CHECK(d.shock_speed() == Approx(2 * c_l).epsilon(1e-15));  // the dry front
    CHECK(d.rarefaction_head_speed() == Approx(-c_l).epsilon(1e-15));
    CHECK(d.rarefaction_tail_speed() == Approx(2 * c_l).epsilon(1e-15));
    for (const double t : {0.1, 1.0, 7.3}) {
      CAPTURE(t);
      // 1e-13: the header recomputes xi = (x - x0) / t, a few ulp of |x| / t, and |dh/dxi| <=
      // (2/3) h_l / c_l, |du/dxi| = 2/3. The grid hits the front tip xi = 2 c_l, where the
      // depth is 0 on both sides but the velocity jumps from 2 c_l to the dry bed's 0, so there
      // only the depth is compared.
      for (int i = 0; i <= 400; ++i) {
        const double xi = (-1.5 + 4.0 * i / 400) * c_l;
        const auto s = d.at(k.x0 + xi * t, t);
        const auto r = ritter(xi, k.h_l, k.g);
        CAPTURE(xi);
        CHECK(std::abs(s.depth - r.depth) <= 1e-13 * k.h_l);
        if (std::abs(xi - 2 * c_l) > 1e-9 * c_l)
          CHECK(std::abs(s.velocity - r.velocity) <= 1e-13 * c_l);
      }
      const auto dam = d.at(k.x0, t);  // the dam site: xi = 0, for all t > 0
      CHECK(dam.depth == Approx(4 * k.h_l / 9).epsilon(1e-14));
      CHECK(dam.velocity == Approx(2 * c_l / 3).epsilon(1e-14));
      const double front = k.x0 + 2 * c_l * t;
      CHECK(d.at(front - 1e-9 * c_l * t, t).depth > 0);  // just behind: still wet
      const auto ahead = d.at(front + 1e-9 * c_l * t, t);
      CHECK(ahead.depth == 0);
      CHECK(ahead.velocity == 0);
    }
  }
}

TEST_CASE("middle state: Riemann invariant and Rankine-Hugoniot mass and momentum to 1e-12",
          "[diag][shallow_water]") {
  // In the frame of the bore (speed s) the water arrives at w_r = -s and leaves at
  // w_m = u_m - s; mass h w and momentum h w^2 + g h^2 / 2 must be the same on both sides.
  // w_m = -h_r s / (h_m - h_r) is a cancellation of two O(c_l) numbers, so the shock-frame
  // fluxes are known to ~ eps h_m / h_r relative at best: 1e-12 holds for h_r / h_l >= 1e-4
  // (h_m / h_r <= 240); smaller ratios are covered by the limit and robustness cases below.
  for (const double h_l : {1.0, 3.7})
    for (const double g : {9.81, 1.62})
      for (const double r : {1e-4, 1e-3, 0.01, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 0.9, 0.99}) {
        CAPTURE(h_l, g, r);
        const double h_r = r * h_l;
        const ShallowWaterDamBreak d(h_l, h_r, g);
        const double h_m = d.middle_depth(), u_m = d.middle_velocity(), s = d.shock_speed();
        const double c_l = std::sqrt(g * h_l), c_m = std::sqrt(g * h_m), c_r = std::sqrt(g * h_r);
        CHECK(h_r < h_m);
        CHECK(h_m < h_l);
        CHECK(u_m > 0);
        // invariant along the fan's characteristics, u + 2 c = 2 c_l
        CHECK(std::abs(u_m + 2 * c_m - 2 * c_l) <= 1e-12 * 2 * c_l);
        const double w_m = u_m - s, w_r = -s;
        const double mass_m = h_m * w_m, mass_r = h_r * w_r;
        CHECK(std::abs(mass_m - mass_r) <= 1e-12 * std::abs(mass_r));
        const double mom_m = h_m * w_m * w_m + g * h_m * h_m / 2;
        const double mom_r = h_r * w_r * w_r + g * h_r * h_r / 2;
        CHECK(std::abs(mom_m - mom_r) <= 1e-12 * mom_r);
        // Lax's entropy condition: supercritical into the still water, subcritical behind it
        // (a physical, energy-dissipating bore, not an expansion shock)
        CHECK(s > c_r);
        CHECK(u_m - c_m < s);
        CHECK(s < u_m + c_m);
        // the waves in order: fan head, fan tail, bore
        CHECK(d.rarefaction_head_speed() == Approx(-c_l).epsilon(1e-15));
        CHECK(d.rarefaction_head_speed() < d.rarefaction_tail_speed());
        CHECK(std::abs(d.rarefaction_tail_speed() - (u_m - c_m)) <= 1e-12 * c_l);
        CHECK(d.rarefaction_tail_speed() < s);
      }
}

TEST_CASE("mass: the depth integral over the whole wave equals the initial volume",
          "[diag][shallow_water]") {
  // Trapezoid rule on n intervals of dx over [a, b], which holds every wave (speeds lie in
  // [-c_l, 2 c_l]). Its error is bounded cell by cell: a depth jump J inside a cell costs at
  // most J dx / 2 (the bore, J = h_m - h_r); a slope jump sigma at most sigma dx^2 / 8 (the fan
  // head and tail, sigma <= max |dh/dx| = 2 c_l / (3 g t)); the fan's curvature
  // h'' = 2 / (9 g t^2) over its width 3 c_l t at most (3 c_l t) h'' dx^2 / 12; plus the sum's
  // round-off, below n eps V0.
  const double h_l = 1, g = 9.81, x0 = 0.37, t = 1.3;
  const double c_l = std::sqrt(g * h_l);
  const double a = x0 - 1.5 * c_l * t, b = x0 + 2.5 * c_l * t;
  const int n = 200000;
  const double dx = (b - a) / n;
  for (const double r : {0.0, 0.01, 0.1, 0.5, 0.9}) {
    CAPTURE(r);
    const ShallowWaterDamBreak d(h_l, r * h_l, g, x0);
    const double v0 = h_l * (x0 - a) + r * h_l * (b - x0);
    const double jump = d.middle_depth() - r * h_l;
    const double bound = jump * dx / 2 + 2 * (2 * c_l / (3 * g * t)) * dx * dx / 8 +
                         3 * c_l * t * (2 / (9 * g * t * t)) * dx * dx / 12 +
                         n * std::numeric_limits<double>::epsilon() * v0;
    const double v = volume(d, a, b, t, n);
    CAPTURE(v, v0, v - v0, bound);
    CHECK(std::abs(v - v0) <= bound);
    CHECK(std::abs(v - v0) <= 1e-6 * v0);
    // the initial state itself: one jump h_l - h_r at x0
    const double bound0 =
        (h_l - r * h_l) * dx / 2 + n * std::numeric_limits<double>::epsilon() * v0;
    CHECK(std::abs(volume(d, a, b, 0, n) - v0) <= bound0);
  }
}

TEST_CASE("continuity at the fan's head and tail, depth non-increasing along x",
          "[diag][shallow_water]") {
  const double h_l = 1, g = 9.81, t = 2;
  const double c_l = std::sqrt(g * h_l);
  for (const double r : {0.01, 0.1, 0.3, 0.5, 0.9}) {
    CAPTURE(r);
    const ShallowWaterDamBreak d(h_l, r * h_l, g);
    const double h_m = d.middle_depth(), u_m = d.middle_velocity(), s = d.shock_speed();
    const auto at = [&](double xi) { return d.at(xi * t, t); };
    // either side of a fan edge at +-delta: |dh/dxi| <= (2/3) h_l / c_l and du/dxi = 2/3 in the
    // fan, zero outside, so the two sides differ by at most (2/3) 2 delta (in h_l / c_l units).
    const double delta = 1e-9 * c_l;
    const double tol_h = 2 * delta / c_l * h_l, tol_u = 2 * delta;
    const double tail = d.rarefaction_tail_speed(), head = d.rarefaction_head_speed();
    for (const double edge : {head, tail}) {
      CAPTURE(edge);
      const auto before = at(edge - delta), after = at(edge + delta);
      CHECK(std::abs(before.depth - after.depth) <= tol_h);
      CHECK(std::abs(before.velocity - after.velocity) <= tol_u);
    }
    CHECK(std::abs(at(tail + delta).depth - h_m) <= tol_h);
    CHECK(std::abs(at(tail - delta).depth - h_m) <= tol_h);
    CHECK(std::abs(at(tail - delta).velocity - u_m) <= tol_u);
    CHECK(std::abs(at(head - delta).depth - h_l) <= tol_h);
    CHECK(std::abs(at(head + delta).velocity) <= tol_u);
    // the plateau is exactly the middle state; the bore is a jump down to still water
    for (const double f : {0.01, 0.5, 0.99}) {
      const auto m = at(tail + f * (s - tail));
      CHECK(m.depth == h_m);
      CHECK(m.velocity == u_m);
    }
    const auto ahead = at(s * (1 + 1e-12));
    CHECK(ahead.depth == r * h_l);
    CHECK(ahead.velocity == 0);
    // the depth falls monotonically from h_l to h_r along x (fan, plateau, bore)
    double prev = infinity;
    for (int i = 0; i <= 2000; ++i) {
      const double h = at((-1.2 + 3.4 * i / 2000) * c_l).depth;
      CHECK(h <= prev);
      prev = h;
    }
  }
}

TEST_CASE("h_right -> 0+: the middle state tends to Ritter's at the asymptotic rate",
          "[diag][shallow_water]") {
  // For eta = h_m / h_l >> r, (eta - r) sqrt((eta + r) / (2 eta)) / sqrt(r) =
  // (eta - r / 2) / sqrt(2 r) (1 + O(r^2 / eta^2)), so (4) becomes eta = a (1 - sqrt(eta)) +
  // a^2 / 16 with a = 2 sqrt(2 r); its root expands as eta / a = 1 - sqrt(a) + 9 a / 16
  // - 5 a^(3/2) / 32 + O(a^2). We check the first three terms with the remainder bound a^(3/2).
  const double h_l = 1.3, g = 9.81, t = 1;
  const double c_l = std::sqrt(g * h_l);
  double last_h_m = infinity;
  for (const double r : {1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 1e-16}) {
    CAPTURE(r);
    const ShallowWaterDamBreak d(h_l, r * h_l, g);
    const double eta = d.middle_depth() / h_l, a = 2 * std::sqrt(2 * r);
    CHECK(std::abs(eta / a - (1 - std::sqrt(a) + 9 * a / 16)) <= std::pow(a, 1.5));
    CHECK(d.middle_depth() < last_h_m);
    last_h_m = d.middle_depth();
    // u_m = 2 c_l (1 - sqrt(eta)) and s -> 2 c_l at the same rate sqrt(eta) = O(r^(1/4))
    CHECK(std::abs(d.middle_velocity() / (2 * c_l) - 1) <= 1.01 * std::sqrt(eta));
    CHECK(std::abs(d.shock_speed() / (2 * c_l) - 1) <= 1.01 * std::sqrt(eta));
    // the profile: Ritter's and this one share the fan up to the tail and differ only on the
    // plateau and bore, where both lie within [0, h_m] (depth) and [0, 2 c_l h_m] (discharge)
    double dh = 0, dq = 0;
    for (int i = 0; i <= 4000; ++i) {
      const double xi = (-1.2 + 3.4 * i / 4000) * c_l;
      const auto s = d.at(xi * t, t);
      const auto rit = ritter(xi, h_l, g);
      dh = std::max(dh, std::abs(s.depth - rit.depth));
      dq = std::max(dq, std::abs(s.depth * s.velocity - rit.depth * rit.velocity));
    }
    CHECK(dh <= d.middle_depth() * (1 + 1e-12));
    CHECK(dq <= 2 * c_l * d.middle_depth() * (1 + 1e-12));
  }
}

TEST_CASE("h_r / h_l = 0.01, 0.1, 0.5, 0.9: the state from a bisection of the celerity polynomial",
          "[diag][shallow_water]") {
  for (const double r : {0.1, 0.5, 0.01, 0.9}) {
    for (const double g : {9.81, 1.62}) {
      CAPTURE(r, g);
      const double h_l = 1, h_r = r * h_l;
      const ShallowWaterDamBreak d(h_l, h_r, g);
      const double c_l = std::sqrt(g * h_l);
      const double c = celerity_polynomial_root(r);  // c_m / c_l
      const double h_m = c * c * h_l, u_m = 2 * (1 - c) * c_l;
      const double s = h_m * u_m / (h_m - h_r);  // mass conservation across the bore
      // The bisection root is good to a few ulp of c (P's terms and slope at the root are
      // O(1e-2..1)); u_m inherits the cancellation in 1 - c (>= 0.025 here) and s that in
      // h_m - h_r (>= 0.049 h_l here): at most ~1e-14 relative.
      CHECK(d.middle_depth() == Approx(h_m).epsilon(1e-13));
      CHECK(d.middle_velocity() == Approx(u_m).epsilon(1e-12));
      CHECK(d.shock_speed() == Approx(s).epsilon(1e-12));
    }
  }
}

TEST_CASE("the classical 0.138: below it the fan covers the dam site at 4 h_l / 9",
          "[diag][shallow_water]") {
  // The fan's tail u_m - c_m stands at x0 when u_m = c_m, i.e. (1) c_m = 2 c_l / 3 and
  // h_m = 4 h_l / 9. Putting c = 2/3 into the celerity polynomial leaves a cubic in
  // rho = h_r / h_l, (4/9 - rho)^2 (4/9 + rho) = (32/81) rho, with one root in (0, 4/9): the
  // classical ratio 0.138 below which the depth at the dam stays Ritter's 4 h_l / 9.
  const double r_star = bisect(
      [](double rho) {
        return -((4.0 / 9 - rho) * (4.0 / 9 - rho) * (4.0 / 9 + rho) - 32.0 / 81 * rho);
      },
      0.0, 4.0 / 9);
  CHECK(r_star > 0.138);
  CHECK(r_star < 0.1385);
  const double h_l = 2, g = 9.81, x0 = -1, t = 3;
  const double c_l = std::sqrt(g * h_l);
  const ShallowWaterDamBreak d(h_l, r_star * h_l, g, x0);
  CHECK(d.middle_depth() == Approx(4 * h_l / 9).epsilon(1e-12));
  CHECK(std::abs(d.rarefaction_tail_speed()) <= 1e-12 * c_l);
  const ShallowWaterDamBreak below(h_l, 0.9 * r_star * h_l, g, x0);
  CHECK(below.rarefaction_tail_speed() > 0);
  CHECK(below.at(x0, t).depth == Approx(4 * h_l / 9).epsilon(1e-14));
  CHECK(below.at(x0, t).velocity == Approx(2 * c_l / 3).epsilon(1e-14));
  const ShallowWaterDamBreak above(h_l, 1.1 * r_star * h_l, g, x0);
  CHECK(above.rarefaction_tail_speed() < 0);
  CHECK(above.at(x0, t).depth == above.middle_depth());
  CHECK(above.middle_depth() > 4 * h_l / 9);
}

TEST_CASE("initial state, self-similarity, Froude similarity, NaN and infinite arguments",
          "[diag][shallow_water]") {
  const double h_l = 1.5, h_r = 0.2, g = 9.81, x0 = 0.4;
  const ShallowWaterDamBreak d(h_l, h_r, g, x0);
  for (const double t : {0.0, -1.0, -infinity}) {
    CAPTURE(t);
    CHECK(d.at(x0 - 1e-12, t).depth == h_l);
    CHECK(d.at(x0, t).depth == h_r);
    CHECK(d.at(x0 + 5, t).depth == h_r);
    CHECK(d.at(x0 - 5, t).velocity == 0);
    CHECK(d.at(x0 + 5, t).velocity == 0);
  }
  // self-similar: the state depends on (x - x0) / t only
  const double c_l = std::sqrt(g * h_l);
  for (int i = 0; i <= 100; ++i) {
    const double xi = (-1.5 + 4.0 * i / 100) * c_l;
    const auto a = d.at(x0 + xi * 0.5, 0.5), b = d.at(x0 + xi * 20, 20);
    CHECK(a.depth == Approx(b.depth).epsilon(1e-13));
    CHECK(a.velocity == Approx(b.velocity).margin(1e-13 * c_l));
  }
  // Froude similarity: h / h_l and u / c_l depend on h_r / h_l only
  const ShallowWaterDamBreak e(4 * h_l, 4 * h_r, 1.62, 3);
  const double c_e = std::sqrt(1.62 * 4 * h_l);
  CHECK(e.middle_depth() / (4 * h_l) == Approx(d.middle_depth() / h_l).epsilon(1e-14));
  CHECK(e.middle_velocity() / c_e == Approx(d.middle_velocity() / c_l).epsilon(1e-14));
  CHECK(e.shock_speed() / c_e == Approx(d.shock_speed() / c_l).epsilon(1e-14));
  // non-finite arguments
  CHECK(std::isnan(d.at(not_a_number, 1).depth));
  CHECK(std::isnan(d.at(0, not_a_number).velocity));
  CHECK(std::isnan(d.at(infinity, infinity).depth));
  CHECK(d.at(-infinity, 1).depth == h_l);
  CHECK(d.at(infinity, 1).depth == h_r);
  CHECK(d.at(7, infinity).depth == d.at(x0, 1).depth);  // t -> inf: the state at the dam site
  CHECK(d.at(7, infinity).velocity == d.at(x0, 1).velocity);
}

TEST_CASE("robust over 1e-300 <= h_r / h_l < 1: finite, ordered and monotone in h_r",
          "[diag][shallow_water]") {
  // h_m rises and u_m falls strictly with h_r (F in (4) decreases with r at fixed eta).
  std::vector<double> rs = {std::numeric_limits<double>::denorm_min(), 1e-300, 1e-200, 1e-100};
  for (double r = 1e-30; r < 0.5; r *= 1.5) rs.push_back(r);
  for (double m = 0.5; m > 1e-15; m /= 1.5) rs.push_back(1 - m);
  rs.push_back(std::nextafter(1.0, 0.0));
  const double h_l = 1, g = 9.81, c_l = std::sqrt(g * h_l);
  double last_h = 0, last_u = infinity;
  for (const double r : rs) {
    CAPTURE(r);
    const ShallowWaterDamBreak d(h_l, r * h_l, g);
    const double h_m = d.middle_depth(), u_m = d.middle_velocity(), s = d.shock_speed();
    CHECK(std::isfinite(h_m));
    CHECK(std::isfinite(u_m));
    CHECK(std::isfinite(s));
    CHECK(h_m >= r * h_l);
    CHECK(h_m <= h_l);
    CHECK(u_m >= 0);
    CHECK(u_m <= 2 * c_l);
    CHECK(s >= std::sqrt(g * r * h_l) * (1 - 1e-15));  // faster than a wave on still water
    CHECK(s <= 2 * c_l * (1 + 1e-15));                 // slower than the dry front
    if (r < 1 - 1e-12) {
      CHECK(h_m > r * h_l);
      CHECK(h_m < h_l);
    }
    CHECK(h_m >= last_h);
    CHECK(u_m <= last_u);
    last_h = h_m;
    last_u = u_m;
  }
}

TEST_CASE("bad input throws std::invalid_argument naming the value and the allowed range",
          "[diag][shallow_water]") {
  using E = std::invalid_argument;
  using Catch::Contains;
  for (const double h : {0.0, -1.0, not_a_number, infinity, -infinity}) {
    CAPTURE(h);
    CHECK_THROWS_AS(ShallowWaterDamBreak(h, 0), E);
  }
  for (const double h : {-0.1, 1.0, 2.0, not_a_number, infinity})
    CHECK_THROWS_AS(ShallowWaterDamBreak(1, h), E);
  for (const double g : {0.0, -9.81, not_a_number, infinity})
    CHECK_THROWS_AS(ShallowWaterDamBreak(1, 0.5, g), E);
  for (const double x0 : {not_a_number, infinity, -infinity})
    CHECK_THROWS_AS(ShallowWaterDamBreak(1, 0.5, 9.81, x0), E);
  CHECK_THROWS_WITH(ShallowWaterDamBreak(-1, 0), Contains("h_left = -1 m") && Contains("> 0"));
  CHECK_THROWS_WITH(ShallowWaterDamBreak(1, 2),
                    Contains("h_right = 2 m") && Contains("[0, h_left) = [0, 1) m"));
  CHECK_THROWS_WITH(ShallowWaterDamBreak(1, 0.5, 0), Contains("g = 0 m/s^2") && Contains("> 0"));
  CHECK_THROWS_WITH(ShallowWaterDamBreak(1, 0.5, 9.81, not_a_number), Contains("x0 = nan m"));
  // the edges of the allowed range are accepted
  CHECK_NOTHROW(ShallowWaterDamBreak(1, 0));
  CHECK_NOTHROW(ShallowWaterDamBreak(1, std::nextafter(1.0, 0.0)));
  CHECK_NOTHROW(ShallowWaterDamBreak(1e-300, 0, 1e-300, -1e300));
}
