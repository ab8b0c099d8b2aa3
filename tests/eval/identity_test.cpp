// IDF1 / IDP / IDR (Ristani et al. 2016) with TrackEval's conventions, on hand-computed cases.
#include <catch2/catch.hpp>

#include "agrimot/eval/identity.hpp"
#include "sequence_builder.hpp"

using agrimot::evaluate_identity;
using agrimot::IdentityResult;
using agrimot::test::sequence;

TEST_CASE("identity of perfect tracking", "[eval][identity]") {
  const auto seq = sequence({{1, 1, 0, 0, 10, 10}, {1, 2, 50, 0, 10, 20}, {2, 1, 1, 0, 10, 10}},
                            {{1, 7, 0, 0, 10, 10}, {1, 9, 50, 0, 10, 20}, {2, 7, 1, 0, 10, 10}});
  const IdentityResult r = evaluate_identity(seq);
  CHECK(r.idtp == 3);
  CHECK(r.idfp == 0);
  CHECK(r.idfn == 0);
  CHECK(r.idf1() == 1.0);
}

TEST_CASE("identity of one ID switch", "[eval][identity]") {
  // Two tracker ids share the object's 4 frames; only one can be its identity: IDTP 2.
  const auto seq = sequence(
      {{1, 1, 0, 0, 10, 10}, {2, 1, 0, 0, 10, 10}, {3, 1, 0, 0, 10, 10}, {4, 1, 0, 0, 10, 10}},
      {{1, 10, 0, 0, 10, 10}, {2, 10, 0, 0, 10, 10}, {3, 20, 0, 0, 10, 10}, {4, 20, 0, 0, 10, 10}});
  const IdentityResult r = evaluate_identity(seq);
  CHECK(r.idtp == 2);
  CHECK(r.idfp == 2);
  CHECK(r.idfn == 2);
  CHECK(r.idf1() == 0.5);
  CHECK(r.idp() == 0.5);
  CHECK(r.idr() == 0.5);
}

TEST_CASE("identity takes the best global id mapping, not the largest pair first",
          "[eval][identity]") {
  // Object a in frames 1-4, object b in frames 5-7. Tracker p covers a in 1-3 and b in 5-7,
  // tracker q covers a in frame 4. Greedy a-p (3) leaves b unmatched; a-q + b-p gives 1 + 3 = 4.
  std::vector<agrimot::test::Row> gt, tr;
  for (std::size_t t = 1; t <= 4; ++t) gt.push_back({t, 1, 0, 0, 10, 10});
  for (std::size_t t = 5; t <= 7; ++t) gt.push_back({t, 2, 0, 0, 10, 10});
  for (std::size_t t = 1; t <= 7; ++t) {
    if (t != 4) tr.push_back({t, 100, 0, 0, 10, 10});
  }
  tr.push_back({4, 200, 0, 0, 10, 10});
  const IdentityResult r = evaluate_identity(sequence(gt, tr));
  CHECK(r.idtp == 4);
  CHECK(r.idfn == 3);
  CHECK(r.idfp == 3);
  CHECK(r.idf1() == Approx(4.0 / 7.0).margin(1e-15));
}

TEST_CASE("identity counts a pair only at IoU >= 0.5", "[eval][identity]") {
  // IoU exactly 0.5 (5x10 inside 10x10) counts; 0.4 does not.
  const IdentityResult at =
      evaluate_identity(sequence({{1, 1, 0, 0, 10, 10}}, {{1, 2, 0, 0, 5, 10}}));
  CHECK(at.idtp == 1);
  const IdentityResult below =
      evaluate_identity(sequence({{1, 1, 0, 0, 10, 10}}, {{1, 2, 0, 0, 4, 10}}));
  CHECK(below.idtp == 0);
  CHECK(below.idfn == 1);
  CHECK(below.idfp == 1);
}

TEST_CASE("identity of an empty tracker", "[eval][identity]") {
  const IdentityResult r =
      evaluate_identity(sequence({{1, 1, 0, 0, 10, 10}, {2, 1, 0, 0, 10, 10}}, {}));
  CHECK(r.idfn == 2);
  CHECK(r.idtp == 0);
  CHECK(r.idf1() == 0.0);
}
