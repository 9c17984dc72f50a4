// ISM's choice between its two traced partitions (algorithms/pipeline/path_order_choice.h),
// on the numbers measured on shared pairs.
#include <catch2/catch.hpp>

#include "algorithms/pipeline/path_order_choice.h"

using ism::PathOrder;
using ism::TracedPartition;

TEST_CASE("the bound decides between partitions of similar size", "[pipeline][path_order]") {
  // bust 302 / 314: the longer's bound is far lower.
  CHECK(ism::choose_path_order({true, 16.78, 55500}, {true, 1.1425, 55349}) == PathOrder::longer);
  // spot / 381 from 21 landmarks: A's is lower; the longer's meshes are 12 % larger.
  CHECK(ism::choose_path_order({true, 1.3367, 14015}, {true, 1.6070, 15759}) == PathOrder::a_length);
  // bob / donut: near 1, an excess smaller by more than a tenth.
  CHECK(ism::choose_path_order({true, 1.042809, 8172}, {true, 1.038022, 8217}) == PathOrder::longer);
  // 381 / 391: excesses within a tenth keep A's.
  CHECK(ism::choose_path_order({true, 1.174139, 14992}, {true, 1.172148, 15039}) == PathOrder::a_length);
}

TEST_CASE("much smaller refined meshes win over the bound", "[pipeline][path_order]") {
  // 3holes / 3torus: A's bound is lower, the longer's meshes a third smaller.
  CHECK(ism::choose_path_order({true, 1.5888, 12347}, {true, 2.0084, 8408}) == PathOrder::longer);
  // And the other way round: a lower bound does not keep much larger meshes.
  CHECK(ism::choose_path_order({true, 2.0, 1000}, {true, 1.1, 1300}) == PathOrder::a_length);
  // A quarter is the line: 1250 against 1000 is not more than a quarter larger.
  CHECK(ism::choose_path_order({true, 2.0, 1000}, {true, 1.1, 1250}) == PathOrder::longer);
  CHECK(ism::choose_path_order({true, 2.0, 1000}, {true, 1.1, 1251}) == PathOrder::a_length);
}

TEST_CASE("a failed order leaves the other", "[pipeline][path_order]") {
  // pyramid / Eiffel: the longer order kept inserting features and counts as failed.
  CHECK(ism::choose_path_order({true, 2.2419, 56799}, TracedPartition{}) == PathOrder::a_length);
  CHECK(ism::choose_path_order(TracedPartition{}, {true, 3.0, 99999}) == PathOrder::longer);
  CHECK(ism::choose_path_order(TracedPartition{}, TracedPartition{}) == PathOrder::a_length);
}
