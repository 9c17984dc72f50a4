// The metric of a chart piece and the quotient of two metrics that ISM's symmetric
// stretch is made of: exact on an isometry, the ratio of scales on a uniform scaling,
// and positive, huge or infinite, never NaN or negative, where products of metrics of
// very different scales overflow or nearly singular ones cancel (the level energy of
// fertility / pyramid frame printed nan).
#include <catch2/catch.hpp>

#include <cmath>

#include "algorithms/ism/piece_metric.h"

namespace ism {

TEST_CASE("piece metrics: isometry, scaling, and no NaN at extreme scales", "[ism][numbers]") {
  const ChartTriangle chart{Point_2(0, 0), Point_2(1, 0), Point_2(0, 1)};
  const std::array<Point_3, 3> flat{Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0)};
  const std::optional<Metric> identity = metric_of(chart, flat);
  REQUIRE(identity);
  CHECK(identity->g11 == 1);
  CHECK(identity->g12 == 0);
  CHECK(identity->g22 == 1);
  CHECK(trace_of_quotient(*identity, *identity) == 2);
  // Space scaled by 4: the metric by 16, the quotient's trace by 16 one way, 1/16 the other.
  const std::array<Point_3, 3> big{Point_3(0, 0, 0), Point_3(4, 0, 0), Point_3(0, 4, 0)};
  const std::optional<Metric> scaled = metric_of(chart, big);
  REQUIRE(scaled);
  CHECK(trace_of_quotient(*identity, *scaled) == 32);
  CHECK(trace_of_quotient(*scaled, *identity) == 0.125);
  // A clockwise chart triangle carries no metric.
  CHECK_FALSE(metric_of({Point_2(0, 0), Point_2(0, 1), Point_2(1, 0)}, flat));
  // Metrics 10^310 apart: one way the quotient is beyond doubles (infinite), the other
  // way its direct form divides by det = 10^320 - 0.25 10^320 = inf - inf (NaN before).
  const Metric tiny{1e-150, 0.5e-150, 1e-150}, huge{1e160, 0.5e160, 1e160};
  const double up = trace_of_quotient(tiny, huge), down = trace_of_quotient(huge, tiny);
  CHECK(std::isinf(up));
  CHECK_FALSE(std::isnan(down));
  CHECK(down == Approx(2e-310).epsilon(1e-9));
  // Sheared: tr(G^-1 H) = (1 + 1.62 + 1) / 0.19 10^-200, with det G overflowing.
  const Metric huge_sheared{1e200, 0.9e200, 1e200}, unit_sheared{1, -0.9, 1};
  const double sheared = trace_of_quotient(huge_sheared, unit_sheared);
  CHECK_FALSE(std::isnan(sheared));
  CHECK(sheared == Approx(3.62 / 0.19 * 1e-200).epsilon(1e-9));
  // Nearly singular: G's det is a rounding residue and the numerator cancels to zero or
  // below; the value must stay positive (a minimizer would chase a negative energy).
  const double e = std::ldexp(1.0, -30);
  const Metric thin{1, 1 - e, 1}, along{1, -(1 - e), 1};
  for (const Metric& g : {thin, along})
    for (const Metric& h : {thin, along}) {
      const double t = trace_of_quotient(g, h);
      CHECK(t > 0);
      CHECK(t >= 2 * std::sqrt(h.det() / g.det()) * (1 - 1e-6));
    }
  // Found by search: both determinants positive (rounding residues), and the direct
  // numerator rounds to -5.55e-17.
  const Metric g{0.6349760889308982, -0.481436865452697, 0.3650239110691018},
      h{0.7050700259066219, -0.5345818701945211, 0.40531828817031523};
  REQUIRE(g.det() > 0);
  REQUIRE(h.det() > 0);
  REQUIRE(g.g22 * h.g11 - 2 * g.g12 * h.g12 + g.g11 * h.g22 < 0);
  CHECK(trace_of_quotient(g, h) > 0);  // its size is noise, like both determinants
}

}  // namespace ism
