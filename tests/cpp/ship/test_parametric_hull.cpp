// The parametric hull from L, B, T, Cb, Cw, Cm, LCB (docs/theory/parametric_hull.md): its own hydrostatics return the
// requested coefficients (identities of the construction, on the hull's integration rule), its sections their
// breadth, draft and area; bad particulars name the parameter.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "nami/core/error.hpp"
#include "nami/ship/parametric_hull.hpp"
#include "nami_testing.hpp"

namespace test_parametric_hull {

using namespace nami::ship;

// Fukuda (1966) Table 2: the 150 m cargo ship (L/B 7, L/d 17.5, Cb 0.700, Cw 0.787, Cm 0.986, LCB 0.005 L forward)
// and the 300 m tanker (L/B 6, L/d 17.5, Cb 0.830, Cw 0.891, Cm 0.993, LCB 0.034 L forward).
ParametricHullParticulars cargo_ship() {
  ParametricHullParticulars p;
  p.length = 150.0, p.beam = 150.0 / 7.0, p.draft = 150.0 / 17.5;
  p.block_coefficient = 0.700, p.waterplane_coefficient = 0.787, p.midship_coefficient = 0.986, p.lcb = 0.005 * 150.0;
  return p;
}
ParametricHullParticulars tanker() {
  ParametricHullParticulars p;
  p.length = 300.0, p.beam = 50.0, p.draft = 300.0 / 17.5;
  p.block_coefficient = 0.830, p.waterplane_coefficient = 0.891, p.midship_coefficient = 0.993, p.lcb = 0.034 * 300.0;
  return p;
}

void expect_particulars(const ParametricHullParticulars& p) {
  SCOPED_TRACE("L = " + std::to_string(p.length) + ", p = " + std::to_string(p.parallel_middle_body));
  const ParametricHull ship = parametric_hull(p);
  const double rho = 1025.0;
  const auto h = hull_hydrostatics(ship.hull, rho);
  const double L = p.length, B = p.beam, T = p.draft;
  // Identities of the construction: the exponents are solved on the same rule hull_hydrostatics integrates with.
  EXPECT_NEAR(h.volume / (L * B * T), p.block_coefficient, 1e-10);
  EXPECT_NEAR(h.block_coefficient, p.block_coefficient, 1e-10);
  EXPECT_NEAR(h.lcb / L, p.lcb / L, 1e-10);
  EXPECT_NEAR(h.waterplane_area / (L * B), p.waterplane_coefficient, 1e-10);
  EXPECT_NEAR(h.draft, T, 1e-12 * T);
  const std::size_t mid = ship.hull.x.size() / 2;
  EXPECT_NEAR(ship.hull.x[mid], 0.0, 1e-12 * L);
  EXPECT_NEAR(h.sectional_area[mid] / (B * T), p.midship_coefficient, 1e-12);
  EXPECT_NEAR(2.0 * ship.hull.sections[mid].half_beam(), B, 1e-12 * B);
  EXPECT_EQ(ship.kind.front(), ParametricSectionKind::pointed);
  EXPECT_EQ(ship.kind.back(), ParametricSectionKind::pointed);
  EXPECT_GT(ship.sac_exponent_aft, 1.0);
  EXPECT_GT(ship.sac_exponent_fore, 1.0);
  // Every section: draft T and area sigma b T (the Lewis polygon scaled across, or the chine fallback).
  for (std::size_t i = 1; i + 1 < ship.hull.x.size(); ++i) {
    const auto& s = ship.hull.sections[i];
    EXPECT_NEAR(s.draft(), T, 1e-12 * T) << i;
    EXPECT_NEAR(s.area(), ship.area_coefficient[i] * 2.0 * s.half_beam() * T, 1e-10 * B * T) << i;
  }
}

TEST(ParametricHull, FukudaShipsReturnTheirCoefficients) {
  expect_particulars(cargo_ship());
  expect_particulars(tanker());
  auto with_body = cargo_ship();
  with_body.parallel_middle_body = 0.2;
  with_body.block_coefficient = 0.75, with_body.waterplane_coefficient = 0.84;
  with_body.lcb = -0.01 * with_body.length;  // aft of midship
  with_body.stations = 41;
  expect_particulars(with_body);
}

TEST(ParametricHull, ExponentsTendToTheClosedForm) {
  // With many stations the rule's integrals tend to the curve's closed forms: half areas n / (n + 1) with
  // (A_aft + A_fore) / 2 = Cb / Cm and the first moments n / (2 (n + 2)) giving LCB (docs/theory/parametric_hull.md).
  auto p = cargo_ship();
  p.stations = 401;
  const auto ship = parametric_hull(p);
  const double na = ship.sac_exponent_aft, nf = ship.sac_exponent_fore;
  const double Aa = na / (na + 1.0), Af = nf / (nf + 1.0);
  const double Ma = na / (2.0 * (na + 2.0)), Mf = nf / (2.0 * (nf + 2.0));
  EXPECT_NEAR(0.5 * (Aa + Af), p.block_coefficient / p.midship_coefficient, 2e-6);
  EXPECT_NEAR((Mf - Ma) / (Aa + Af) * 0.5 * p.length, p.lcb, 2e-6 * p.length);
  const double ma = ship.waterline_exponent_aft, mf = ship.waterline_exponent_fore;
  EXPECT_NEAR(0.5 * (ma / (ma + 1.0) + mf / (mf + 1.0)), p.waterplane_coefficient, 2e-6);
  EXPECT_NEAR(ma / na, mf / nf, 1e-12);  // one kappa
}

TEST(ParametricHull, FineEndsFallBackToChineSections) {
  // Near the ends B/2T is small and sigma outside the conventional Lewis range: the chine section keeps the area.
  const auto ship = parametric_hull(tanker());
  int lewis = 0, chine = 0;
  for (auto k : ship.kind) lewis += k == ParametricSectionKind::lewis, chine += k == ParametricSectionKind::chine;
  EXPECT_GT(lewis, 0);
  EXPECT_EQ(lewis + chine + 2, static_cast<int>(ship.kind.size()));
  EXPECT_EQ(to_string(ParametricSectionKind::chine), "chine");
}

void expect_invalid(ParametricHullParticulars p, const std::string& name) {
  try {
    (void)parametric_hull(p);
    ADD_FAILURE() << "no InvalidArgument for " << name;
  } catch (const nami::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

TEST(ParametricHull, InvalidParticulars) {
  auto p = cargo_ship();
  p.block_coefficient = 0.99;  // > Cm
  expect_invalid(p, "block coefficient Cb");
  p = cargo_ship(), p.block_coefficient = 0.45;  // below Cm / 2: a kinked curve
  expect_invalid(p, "block coefficient Cb");
  p = cargo_ship(), p.waterplane_coefficient = 0.69;  // < Cb
  expect_invalid(p, "waterplane coefficient Cw");
  p = cargo_ship(), p.waterplane_coefficient = 1.0;
  expect_invalid(p, "waterplane coefficient Cw");
  p = cargo_ship(), p.waterplane_coefficient = 0.7005;  // > Cb but below Cp = 0.710: kappa < 1, the ends' sections fuller than their boxes
  expect_invalid(p, "waterplane coefficient Cw");
  p = cargo_ship(), p.midship_coefficient = 1.2;
  expect_invalid(p, "midship coefficient Cm");
  p = cargo_ship(), p.lcb = 0.2 * p.length;  // out of reach
  expect_invalid(p, "LCB");
  p = cargo_ship(), p.lcb = std::nan("");
  expect_invalid(p, "LCB");
  p = cargo_ship(), p.length = std::nan("");
  expect_invalid(p, "length L");
  p = cargo_ship(), p.beam = -1.0;
  expect_invalid(p, "beam B");
  p = cargo_ship(), p.draft = 0.0;
  expect_invalid(p, "draft T");
  p = cargo_ship(), p.stations = 20;
  expect_invalid(p, "stations");
  p = cargo_ship(), p.parallel_middle_body = 0.9;
  expect_invalid(p, "parallel middle body");
  p = cargo_ship(), p.points = 2;
  expect_invalid(p, "points");
}

}  // namespace test_parametric_hull
