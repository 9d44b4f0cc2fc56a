// bar_surface_factors (`Bond surface = bar surface`): the links anchored on an element
// share pi d times the length of the element that their DEs cover, R on either side of
// each anchor, neighbours' anchors included.
#include <spall/bars/bar_part.h>
#include <spall/bond/bar_surface.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
  using spall::base::Vec3;
  using spall::bond::BondLink;

  BondLink
  link_at (const std::uint32_t element, const double s0, const double radius)
  {
    BondLink link;
    link.element = link.normal_element = element;
    link.s0 = s0;
    link.d0 = 0.01;
    link.radius = radius;
    link.surface = M_PI * radius * radius;
    return link;
  }

  TEST (BarSurface, LinksShareTheCoveredSurfaceOfTheirElement)
  {
    // Three 10 mm elements along x, Ø10. Element 0 is covered whole by its anchors
    // (R = 3 mm at 2 and 8 mm) and those of element 1; element 1 by its own at 1, 5 and
    // 9 mm (R = 2 mm) and its neighbours'; element 2 only from 10 to 10 + 0.5 + 1.5 mm
    // (its one DE, R = 1.5 mm at 0.5 mm): the concrete ends there.
    const std::vector<Vec3> x{{0., 0., 0.}, {0.01, 0., 0.}, {0.02, 0., 0.}, {0.03, 0., 0.}};
    const std::vector<std::array<std::uint32_t, 2>> nodes{{{0, 1}}, {{1, 2}}, {{2, 3}}};
    const std::uint32_t none = spall::bars::BarPart::no_element;
    const std::vector<std::array<std::uint32_t, 2>> neighbours{{{none, 1}}, {{0, 2}}, {{1, none}}};
    const std::vector<double> diameters (3, 0.01);
    const std::vector<BondLink> links{link_at (0, 0.002, 0.003), link_at (0, 0.008, 0.003),
                                      link_at (1, 0.001, 0.002), link_at (1, 0.005, 0.002),
                                      link_at (1, 0.009, 0.002), link_at (2, 0.0005, 0.0015)};
    const auto factor = spall::bond::bar_surface_factors (links, {x, nodes, neighbours, diameters});
    ASSERT_EQ (factor.size (), 3u);
    const double pi_d = M_PI * 0.01;
    EXPECT_NEAR (factor[0], pi_d * 0.010 / (2. * M_PI * 9e-6), 1e-12 * factor[0]);
    EXPECT_NEAR (factor[1], pi_d * 0.010 / (3. * M_PI * 4e-6), 1e-12 * factor[1]);
    EXPECT_NEAR (factor[2], pi_d * 0.002 / (M_PI * 2.25e-6), 1e-12 * factor[2]);
  }

  TEST (BarSurface, ElementWithoutLinksKeepsFactorOne)
  {
    const std::vector<Vec3> x{{0., 0., 0.}, {0., 0.01, 0.}, {0., 0.02, 0.}};
    const std::vector<std::array<std::uint32_t, 2>> nodes{{{0, 1}}, {{1, 2}}};
    const std::uint32_t none = spall::bars::BarPart::no_element;
    const std::vector<std::array<std::uint32_t, 2>> neighbours{{{none, 1}}, {{0, none}}};
    const std::vector<double> diameters (2, 0.008);
    // One DE of R = 2 mm anchored at 5 mm: it covers 4 mm of element 0, none of 1.
    const std::vector<BondLink> links{link_at (0, 0.005, 0.002)};
    const auto factor = spall::bond::bar_surface_factors (links, {x, nodes, neighbours, diameters});
    EXPECT_NEAR (factor[0], M_PI * 0.008 * 0.004 / (M_PI * 4e-6), 1e-12 * factor[0]);
    EXPECT_EQ (factor[1], 1.);
  }
} // namespace
