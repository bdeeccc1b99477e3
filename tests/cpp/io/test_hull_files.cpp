// PDStrip and GHS hull geometry files read into nami's Hull: hand-written box barges and V hulls whose hydrostatics are
// closed forms (tests/reference/hulls/), Fortran list-directed details, and every malformed-input path naming its line.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "nami/core/error.hpp"
#include "nami/io/hull_file.hpp"
#include "nami_testing.hpp"

namespace test_hull_files {

using namespace nami;
using namespace nami::io;
using nami::testing::near_relative;
using nami::testing::reference_dir;

// Throws E whose message contains every one of `parts`.
template <class E, class F>
::testing::AssertionResult throws_with(F&& f, std::initializer_list<std::string> parts) {
  try {
    f();
  } catch (const E& e) {
    const std::string m = e.what();
    for (const auto& p : parts)
      if (m.find(p) == std::string::npos) return ::testing::AssertionFailure() << "message `" << m << "` lacks `" << p << "`";
    return ::testing::AssertionSuccess();
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "wrong exception: " << e.what();
  }
  return ::testing::AssertionFailure() << "no exception";
}

// Box L x B x T: V = L B T, LCB = 0 (stations symmetric about x = 0), KB = T/2, A_w = L B, BM_T = B^2 / (12 T),
// BM_L = L^2 / (12 T), Cb = 1; the integration over stations is exact for constant sections.
void expect_box(const ship::Hull& hull, double L, double B, double T, double x_mid) {
  const auto h = ship::hull_hydrostatics(hull, 1025.0);
  EXPECT_TRUE(near_relative(h.volume, L * B * T, 1e-12));
  EXPECT_TRUE(near_relative(h.displacement, 1025.0 * L * B * T, 1e-12));
  EXPECT_NEAR(h.lcb, x_mid, 1e-12 * L);
  EXPECT_TRUE(near_relative(h.kb, 0.5 * T, 1e-12));
  EXPECT_TRUE(near_relative(h.waterplane_area, L * B, 1e-12));
  EXPECT_TRUE(near_relative(h.bm_transverse, B * B / (12.0 * T), 1e-12));
  EXPECT_TRUE(near_relative(h.bm_longitudinal, L * L / (12.0 * T), 1e-12));
  EXPECT_TRUE(near_relative(h.block_coefficient, 1.0, 1e-12));
  EXPECT_TRUE(near_relative(h.draft, T, 1e-12));
}

TEST(PdstripGeometry, BoxBargeFixture) {
  // tests/reference/hulls/box_barge.pdstrip: 5 sections, sym = T, with repeat counts (3*0.0), commas, a d exponent, a
  // record split over lines and one on a single line, and comments after the last value of a record.
  const auto file = read_hull_file(reference_dir() / "hulls" / "box_barge.pdstrip");
  EXPECT_EQ(file.format, HullFormat::pdstrip);
  EXPECT_DOUBLE_EQ(file.waterline_z, 1.0);  // inferred: the sections' last z
  ASSERT_EQ(file.hull.x.size(), 5u);
  EXPECT_DOUBLE_EQ(file.hull.x.front(), -10.0);
  const auto& s = file.hull.sections[2];
  ASSERT_EQ(s.y.size(), 5u);
  EXPECT_EQ(s.z.front(), -1.0);  // z from the waterline: K was on the keel
  EXPECT_EQ(s.z.back(), 0.0);
  expect_box(file.hull, 20.0, 4.0, 1.0, 0.0);
  EXPECT_NE(file.description.find("5 sections"), std::string::npos);
  EXPECT_NE(file.description.find("reference draft T = 1 m"), std::string::npos);
  // The same file by its explicit format and waterline.
  HullFileOptions options;
  options.format = HullFormat::pdstrip;
  options.waterline_z = 1.0;
  expect_box(read_hull_file(reference_dir() / "hulls" / "box_barge.pdstrip", options).hull, 20.0, 4.0, 1.0, 0.0);
}

TEST(PdstripGeometry, BothSidesGivenAreHalved) {
  // sym = F: offsets from the starboard waterline to the port waterline. Odd nk: a V section (the keel point on y = 0),
  // area B T / 2 with B = 4, T = 1, KB = 2T/3 (a triangle's centroid), BM_T = (L B^3/12) / (L B T/2) = B^2 / (6 T).
  const std::string v =
      "3 F 1.0\n"
      "0 5 0\n-2 -1 0 1 2\n1 0.5 0 0.5 1\n"
      "1 5 0\n-2 -1 0 1 2\n1 0.5 0 0.5 1\n"
      "2 5 0\n-2 -1 0 1 2\n1 0.5 0 0.5 1\n";
  const auto h = ship::hull_hydrostatics(parse_pdstrip_geometry(v, "v.geo").hull, 1000.0);
  EXPECT_TRUE(near_relative(h.volume, 2.0 * 2.0, 1e-12));
  EXPECT_TRUE(near_relative(h.kb, 2.0 / 3.0, 1e-12));
  EXPECT_TRUE(near_relative(h.bm_transverse, 16.0 / 6.0, 1e-12));
  // Even nk: a trapezoid (bottom 2 m, waterline 4 m, T = 1 m), the keel point added where the bottom crosses y = 0;
  // area 3 m^2, KB = T (b + 2 B) / (3 (b + B)) = 5/9 m from the keel (the centroid of a trapezoid, b at the bottom).
  const std::string t =
      "3 F 1.0\n"
      "0 4 0\n-2 -1 1 2\n1 0 0 1\n"
      "1 4 0\n-2 -1 1 2\n1 0 0 1\n"
      "2 4 0\n-2 -1 1 2\n1 0 0 1\n";
  const auto hull = parse_pdstrip_geometry(t, "t.geo").hull;
  EXPECT_EQ(hull.sections[0].y.size(), 3u);
  EXPECT_EQ(hull.sections[0].y.front(), 0.0);
  const auto ht = ship::hull_hydrostatics(hull, 1000.0);
  EXPECT_TRUE(near_relative(ht.volume, 2.0 * 3.0, 1e-12));
  EXPECT_TRUE(near_relative(ht.kb, 5.0 / 9.0, 1e-12));
}

TEST(PdstripGeometry, PointedEndsAndWaterlineGiven) {
  // A section of zero breadth is a pointed end; an explicit waterline below K's z: z_wl = 2 with K 1 m below the keel.
  const std::string text =
      "3 T 1.0\n"
      "0 2 0\n0 0\n1 2\n"
      "1 3 0\n0 1 1\n1 1 2\n"
      "2 2 0\n0 0\n1 2\n";
  const auto file = parse_pdstrip_geometry(text, "pointed.geo", 2.0);
  EXPECT_TRUE(file.hull.sections[0].y.empty());
  EXPECT_TRUE(file.hull.sections[2].y.empty());
  EXPECT_EQ(file.hull.sections[1].z.front(), -1.0);
  EXPECT_TRUE(near_relative(ship::hull_hydrostatics(file.hull, 1000.0).volume, 8.0 / 3.0, 1e-12));  // Simpson on 0, 2, 0 m^2, h = 1 m
}

TEST(PdstripGeometry, MalformedInputNamesTheLine) {
  const std::string good_head = "3 T 1.0\n0 3 0\n0 1 1\n0 0 1\n1 3 0\n";
  EXPECT_TRUE(throws_with<IoError>([&] { parse_pdstrip_geometry(good_head + "0 1 one\n0 0 1\n", "bad.geo"); },
                                   {"bad.geo:6:", "y [m] of offset point 3 of section 2", "`one`"}));
  EXPECT_TRUE(throws_with<IoError>([&] { parse_pdstrip_geometry(good_head + "0 1 1\n0 0\n", "short.geo"); },
                                   {"short.geo", "the file ends before", "z [m] of offset point 3 of section 2"}));
  EXPECT_TRUE(throws_with<IoError>([] { parse_pdstrip_geometry("three T 1.0\n", "ns.geo"); }, {"ns.geo:1:", "number of sections ns", "`three`"}));
  EXPECT_TRUE(throws_with<IoError>([] { parse_pdstrip_geometry("3 yes 1.0\n", "sym.geo"); }, {"sym.geo:1:", "sym", "`yes`"}));
  EXPECT_TRUE(throws_with<IoError>([] { parse_pdstrip_geometry("3 T -1.0\n", "t.geo"); }, {"t.geo:1:", "reference draft T [m] must be > 0"}));
  EXPECT_TRUE(throws_with<IoError>([] { parse_pdstrip_geometry("2 T 1.0\n", "two.geo"); }, {"two.geo:1:", "[3, 100000]"}));
  EXPECT_TRUE(throws_with<IoError>([&] { parse_pdstrip_geometry(good_head + "0 1 1 /\n", "slash.geo"); }, {"slash.geo:6:", "`/` ends the record"}));
  EXPECT_TRUE(throws_with<IoError>([&] { parse_pdstrip_geometry(good_head + "0 1 1 0 0 nan\n", "nan.geo"); }, {"nan.geo:6:", "finite", "`nan`"}));
  EXPECT_TRUE(throws_with<IoError>([&] { parse_pdstrip_geometry(good_head + "0 2*\n", "null.geo"); }, {"null.geo:6:", "repeat count"}));
  EXPECT_TRUE(throws_with<IoError>([&] { parse_pdstrip_geometry(good_head + "999999999*1\n", "huge.geo"); }, {"huge.geo:6:", "repeat count"}));
  // Geometry nami cannot take: InvalidArgument naming the line and the section.
  EXPECT_TRUE(throws_with<InvalidArgument>([] { parse_pdstrip_geometry("3 T 1.0\n0 3 1 2\n0 1 1\n0 0 1\n", "gap.geo"); },
                                           {"gap.geo:2:", "section 1", "ngap = 1"}));
  EXPECT_TRUE(throws_with<InvalidArgument>([&] { parse_pdstrip_geometry(good_head + "0 1 1\n0 0 1.5\n1 3 0\n0 1 1\n0 0 1\n", "wl.geo"); },
                                           {"wl.geo:5:", "section 2 (x = 1 m)", "waterline z = 1", "got 1.5"}));
  EXPECT_TRUE(throws_with<InvalidArgument>([&] { parse_pdstrip_geometry(good_head + "0.5 1 1\n0 0 1\n1 3 0\n0 1 1\n0 0 1\n", "y0.geo"); },
                                           {"y0.geo:5:", "first y must be 0"}));
  EXPECT_TRUE(throws_with<InvalidArgument>([] { parse_pdstrip_geometry("3 F 1.0\n0 3 0\n-1 0 2\n1 0 1\n1 3 0\n-1 0 2\n1 0 1\n2 3 0\n-1 0 2\n1 0 1\n", "asym.geo"); },
                                           {"asym.geo:2:", "mirror image", "symmetric"}));
  EXPECT_TRUE(throws_with<InvalidArgument>([&] { parse_pdstrip_geometry(good_head + "0 1 0\n0 0 1\n1 3 0\n0 1 1\n0 0 1\n", "sub.geo"); },
                                           {"sub.geo:5:", "fully submerged"}));
  // x not increasing: the hull's own check, naming the station.
  EXPECT_TRUE(throws_with<InvalidArgument>([] { parse_pdstrip_geometry("3 T 1.0\n0 3 0\n0 1 1\n0 0 1\n0 3 0\n0 1 1\n0 0 1\n1 3 0\n0 1 1\n0 0 1\n", "x.geo"); },
                                           {"station x"}));
  EXPECT_THROW(parse_pdstrip_geometry("3 T 1.0\n0 3 0\n0 1 1\n0 0 1\n", "wl.geo", std::nan("")), IoError);  // ends in section 2
}

TEST(GhsGeometry, BoxBargeFixture) {
  // tests/reference/hulls/box_barge.gf: 100 x 20 x 10 ft half sections from the keel to the deck centre, at 4 ft draft;
  // a tank part, a critical point, shell thicknesses, a property table and point lines with codes are skipped.
  HullFileOptions options;
  options.waterline_z = 4.0 * 0.3048;
  const auto file = read_hull_file(reference_dir() / "hulls" / "box_barge.gf", options);
  EXPECT_EQ(file.format, HullFormat::ghs);
  ASSERT_EQ(file.hull.x.size(), 5u);
  // Locations 0 (bow) .. 100 ft, component shift -50 ft: x forward from midship.
  EXPECT_NEAR(file.hull.x.front(), -50.0 * 0.3048, 1e-12);
  EXPECT_NEAR(file.hull.x.back(), 50.0 * 0.3048, 1e-12);
  const auto& s = file.hull.sections[0];
  ASSERT_EQ(s.y.size(), 3u);  // keel, bilge, the side cut at the waterline
  EXPECT_NEAR(s.y.back(), 10.0 * 0.3048, 1e-12);
  expect_box(file.hull, 100.0 * 0.3048, 20.0 * 0.3048, 4.0 * 0.3048, 0.0);
  EXPECT_NE(file.description.find("component HULL.C"), std::string::npos);
  // The component named explicitly gives the same; the tank is not a hull (effectiveness 0.98).
  options.component = "HULL.C";
  expect_box(read_hull_file(reference_dir() / "hulls" / "box_barge.gf", options).hull, 100.0 * 0.3048, 20.0 * 0.3048, 4.0 * 0.3048, 0.0);
  options.component = "FOT1.S";
  EXPECT_TRUE(throws_with<InvalidArgument>([&] { read_hull_file(reference_dir() / "hulls" / "box_barge.gf", options); },
                                           {"component FOT1.S", "effectiveness"}));
}

// A V hull of full sections (both sides, counter-clockwise from the port deck edge through the keel), 10 ft deep,
// 20 ft wide at the deck, at a 5 ft draft: half-breadth 5 ft at the waterline, area 25 ft^2, KB = 2T/3.
std::string v_hull(const std::string& starboard_deck = "10,10") {
  std::string text = "V HULL\n*\nVEE\n3\n";
  for (const char* loc : {"-10", "0", "10"}) text += std::string(loc) + ",3\n-10,10\n0,0\n" + starboard_deck + "\n";
  return text + "**\nHULL\n1\n1\n0,0,0\nVEE\n****\n";
}

TEST(GhsGeometry, FullSectionsCutAtTheWaterline) {
  const double ft = 0.3048;
  const auto file = parse_ghs_geometry(v_hull(), "v.gf", 5.0 * ft);
  const auto h = ship::hull_hydrostatics(file.hull, 1000.0);
  EXPECT_TRUE(near_relative(h.volume, 20.0 * 25.0 * ft * ft * ft, 1e-12));
  EXPECT_TRUE(near_relative(h.kb, 2.0 / 3.0 * 5.0 * ft, 1e-12));
  EXPECT_TRUE(near_relative(h.waterplane_area, 20.0 * 10.0 * ft * ft, 1e-12));
  // Above the keel everywhere: no immersed section, an error from the hull.
  EXPECT_THROW(parse_ghs_geometry(v_hull(), "v.gf", -1.0), InvalidArgument);
}

TEST(GhsGeometry, MalformedInputNamesTheLine) {
  const double ft = 0.3048;
  EXPECT_TRUE(throws_with<InvalidArgument>([] { parse_ghs_geometry(v_hull(), "v.gf", std::nan("")); }, {"v.gf", "no waterline", "--waterline-z-m"}));
  EXPECT_TRUE(throws_with<IoError>([&] { parse_ghs_geometry("V\n*\nVEE\n3\n-10,3\n-10,10\n0;0\n", "semi.gf", ft); },
                                   {"semi.gf:7:", "point 2 of section 1 of shape VEE", "`0;0`"}));
  EXPECT_TRUE(throws_with<IoError>([&] { parse_ghs_geometry("V\n*\nVEE\nthree\n", "n.gf", ft); }, {"n.gf:4:", "number of sections", "`three`"}));
  std::string unclosed = v_hull();
  unclosed.resize(unclosed.size() - 5);
  EXPECT_TRUE(throws_with<IoError>([&] { parse_ghs_geometry(unclosed, "open.gf", ft); }, {"open.gf", "****"}));
  EXPECT_TRUE(throws_with<IoError>([&] { parse_ghs_geometry("V\n*X\n****\n", "rec.gf", ft); }, {"rec.gf:2:", "unknown record"}));
  EXPECT_TRUE(throws_with<IoError>([&] { parse_ghs_geometry("V\n*\nVEE\n2\n0,1\n0,0\n-1,1\n0,0\n****\n", "loc.gf", ft); },
                                   {"loc.gf:7:", "locations [ft] must increase"}));
  // An asymmetric full section.
  EXPECT_TRUE(throws_with<InvalidArgument>([&] { parse_ghs_geometry(v_hull("12,10"), "asym.gf", 5.0 * ft); }, {"asym.gf:", "not symmetric"}));
  // A half section on the port side, and a missing shape.
  EXPECT_TRUE(throws_with<InvalidArgument>(
      [&] { parse_ghs_geometry("V\n*\nS\n3\n0,2\n0,0\n-1,1\n1,2\n0,0\n-1,1\n2,2\n0,0\n-1,1\n**\nH\n0\n1\n0,0,0\nS\n****\n", "port.gf", 0.5 * ft); },
      {"port.gf:", "starboard side"}));
  EXPECT_TRUE(throws_with<InvalidArgument>([&] { parse_ghs_geometry("V\n**\nH\n0\n1\n0,0,0\nNOPE\n****\n", "shape.gf", ft); },
                                           {"shape.gf:3:", "`NOPE` is not defined"}));
  // Several components and no displacement part: the user must choose.
  EXPECT_TRUE(throws_with<InvalidArgument>([&] { parse_ghs_geometry("V\n**\nA\n0\n1\n0,0,0\nS\n**\nB\n0\n1\n0,0,0\nS\n****\n", "two.gf", ft); },
                                           {"two.gf", "--ghs-component", "A, B"}));
}

TEST(HullFile, FormatByExtensionAndContent) {
  EXPECT_EQ(detect_hull_format("hull.csv", ""), HullFormat::offsets_csv);
  EXPECT_EQ(detect_hull_format("HULL.GF", ""), HullFormat::ghs);
  EXPECT_EQ(detect_hull_format("geomet.out", "\n  19 T  0.9639977\n"), HullFormat::pdstrip);
  EXPECT_EQ(detect_hull_format("geomet.out", "5, .true., 1.0\n"), HullFormat::pdstrip);
  EXPECT_TRUE(throws_with<InvalidArgument>([] { detect_hull_format("hull.txt", "x y z\n"); }, {"hull.txt", "--hull-format"}));
  EXPECT_EQ(hull_format_from_string("pdstrip"), HullFormat::pdstrip);
  EXPECT_EQ(to_string(HullFormat::ghs), "ghs");
  EXPECT_THROW(hull_format_from_string("dxf"), InvalidArgument);
  EXPECT_THROW(read_hull_file(reference_dir() / "hulls" / "missing.gf"), IoError);
  HullFileOptions options;
  options.component = "HULL";
  EXPECT_THROW(read_hull_file(reference_dir() / "hulls" / "box_barge.pdstrip", options), InvalidArgument);
}

}  // namespace test_hull_files
