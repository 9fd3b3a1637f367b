// Kernels: normalisation on a lattice, compact support, gradient antisymmetry and consistency.
#include <catch2/catch.hpp>
#include <cmath>
#include <sph/kernels/kernels.hpp>

using namespace sph;

namespace {

/// sum_j W(|x_j|) dx^2 over a square lattice around the origin (offset by `shift` of a cell).
template <class K>
Real lattice_sum_2d(const K& W, Real dx, Real shift) {
  const int n = static_cast<int>(std::ceil(W.support() / dx)) + 2;
  Real s = 0;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j) {
      const Vec2 x((i + shift) * dx, (j + shift) * dx);
      s += W.w(x.norm()) * dx * dx;
    }
  return s;
}

/// Radial integral 2 pi int W r dr by Simpson's rule: the continuous normalisation.
template <class K>
Real radial_integral_2d(const K& W) {
  const int n = 20000;
  const Real R = W.support(), hstep = R / n;
  Real s = 0;
  for (int k = 0; k <= n; ++k) {
    const Real r = k * hstep;
    const Real c = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
    s += c * W.w(r) * r;
  }
  return 2 * M_PI * s * hstep / 3;
}

template <class K>
void check_kernel(const K& W) {
  const Real h = W.h;
  SECTION("continuous normalisation is 1") {
    CHECK(radial_integral_2d(W) == Approx(1).epsilon(1e-9));
  }
  SECTION("lattice normalisation within 1e-3 once h/dx >= 2.2") {
    // At h/dx = 1.3 the lattice sum is 1.0000 (cubic) but 1.010 (Wendland C2): docs/theory.md.
    for (Real ratio : {2.2, 2.5, 3.0}) {
      const Real dx = h / ratio;
      CHECK(std::abs(lattice_sum_2d(W, dx, 0.0) - 1) < 1e-3);
      CHECK(std::abs(lattice_sum_2d(W, dx, 0.5) - 1) < 1e-3);
    }
  }
  SECTION("compact support") {
    CHECK(W.w(W.support()) == Approx(0).margin(1e-12 * W.alpha));
    CHECK(W.w(1.0001 * W.support()) == 0);
    CHECK(W.grad_factor(1.0001 * W.support()) == 0);
    CHECK(W.w(0.999 * W.support()) > 0);
  }
  SECTION("gradient is antisymmetric and matches the finite difference of W") {
    const Vec2 xij(0.37 * h, -0.81 * h);
    const Real r = xij.norm();
    const Vec2 gij = W.grad(xij, r), gji = W.grad(Vec2(-xij), r);
    CHECK((gij + gji).norm() < 1e-14 * gij.norm());
    for (Real q : {0.1, 0.5, 0.99, 1.01, 1.5, 1.9}) {
      const Real rr = q * h, e = 1e-6 * h;
      const Real fd = (W.w(rr + e) - W.w(rr - e)) / (2 * e);
      CHECK(W.grad_factor(rr) * rr == Approx(fd).epsilon(1e-6));
    }
  }
  SECTION("gradient points from j to i downhill: grad_i W . x_ij < 0") {
    for (Real q : {0.05, 0.7, 1.3, 1.95}) CHECK(W.grad_factor(q * h) < 0);
  }
}

}  // namespace

TEST_CASE("cubic spline (seed eq. 3) has the 2D normalisation 15/(7 pi h^2)", "[kernel]") {
  const CubicSpline<2> W(0.013);
  const Real dx = 0.013 / 1.3;  // the usual h = 1.3 dx is already within 1e-3 for the spline
  CHECK(std::abs(lattice_sum_2d(W, dx, 0.0) - 1) < 1e-3);
  CHECK(W.alpha == Approx(15 / (7 * M_PI * 0.013 * 0.013)));
  CHECK(W.w(0) == Approx(W.alpha * 2.0 / 3.0));
  check_kernel(W);
}

TEST_CASE("Wendland C2 kernel", "[kernel]") {
  const WendlandC2<2> W(0.013);
  CHECK(W.w(0) == Approx(7 / (4 * M_PI * 0.013 * 0.013)));
  check_kernel(W);
}

TEST_CASE("kernels are chosen by name", "[kernel]") {
  CHECK(with_kernel<2>("wendland_c2", 0.1, [](const auto& W) { return std::string(W.name); }) ==
        "wendland_c2");
  CHECK(with_kernel<2>("cubic_spline", 0.1, [](const auto& W) { return std::string(W.name); }) ==
        "cubic_spline");
  CHECK_THROWS_AS(with_kernel<2>("gauss", 0.1, [](const auto& W) { return W.h; }),
                  std::invalid_argument);
}

TEST_CASE("a kernel scaled to s h is the kernel built with s h (evolving h)", "[kernel]") {
  const Real h = 0.013;
  for (Real s : {0.9, 1.0, 1.03, 1.1}) {
    const CubicSpline<2> W(h), Ws(s * h);
    const WendlandC2<2> V(h), Vs(s * h);
    for (Real q = 0.01; q < 2.3; q += 0.07) {
      const Real r = q * h;
      CHECK(scaled_grad_factor(W, r, s) == Approx(Ws.grad_factor(r)).epsilon(1e-12).margin(1e-9));
      CHECK(scaled_grad_factor(V, r, s) == Approx(Vs.grad_factor(r)).epsilon(1e-12).margin(1e-9));
    }
  }
}
