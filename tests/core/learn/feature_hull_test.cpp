#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/learn/feature_hull.h"
#include "core/mdp/random_mdp.h"

using namespace styleirl;

namespace {

struct Plane {
  std::vector<double> normal;
  double offset;
  std::vector<int> labels;
};

std::vector<Plane> planes(const FeatureHull& hull) {
  std::vector<Plane> out;
  std::vector<int> labels;
  hull.for_each_facet([&](const FeatureHull::FacetView& f) {
    hull.vertex_labels(f, labels);
    out.push_back({{f.normal.begin(), f.normal.end()}, f.offset, labels});
  });
  return out;
}

double dot(const std::vector<double>& a, const double* b) {
  double s = 0.0;
  for (size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

// Every facet: unit normal, all points on the inner side, its vertices on its plane.
void check_hull(const FeatureHull& hull, const std::vector<double>& points, int dim) {
  const size_t n = points.size() / dim;
  const std::vector<Plane> ps = planes(hull);
  REQUIRE(!ps.empty());
  CHECK(static_cast<int64_t>(ps.size()) == hull.num_facets());
  for (const Plane& p : ps) {
    double norm = 0.0;
    for (double x : p.normal) norm += x * x;
    CHECK(std::sqrt(norm) == Approx(1.0).margin(1e-9));
    CHECK(static_cast<int>(p.labels.size()) >= dim);
    for (size_t i = 0; i < n; ++i) CHECK(dot(p.normal, &points[i * dim]) <= p.offset + 1e-9);
    for (int l : p.labels) {
      CHECK(dot(p.normal, &points[static_cast<size_t>(l) * dim]) == Approx(p.offset).margin(1e-9));
    }
  }
}

std::vector<int> iota(size_t n) {
  std::vector<int> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = static_cast<int>(i);
  return v;
}

}  // namespace

TEST_CASE("a square's hull has four edges with outward normals", "[learn][hull]") {
  const std::vector<double> pts = {0, 0, 1, 0, 1, 1, 0, 1, 0.5, 0.5};
  Result<FeatureHull> hull = FeatureHull::build(2, pts, iota(5));
  REQUIRE(hull.ok());
  CHECK(hull->num_facets() == 4);
  CHECK(hull->num_vertices() == 4);
  check_hull(*hull, pts, 2);
  for (const Plane& p : planes(*hull)) {
    std::set<int> ls(p.labels.begin(), p.labels.end());
    CHECK(ls.count(4) == 0);  // the center is no vertex
  }
}

TEST_CASE("points added one by one give the hull of all of them", "[learn][hull]") {
  for (int dim = 2; dim <= 6; ++dim) {
    SplitMix64 rng(static_cast<uint64_t>(dim));
    std::vector<double> pts;
    for (int i = 0; i < (dim + 1) * dim; ++i) pts.push_back(rng.uniform());
    Result<FeatureHull> hull = FeatureHull::build(dim, pts, iota(dim + 1));
    REQUIRE(hull.ok());
    for (int i = 0; i < 40; ++i) {
      std::vector<double> p(dim);
      for (double& x : p) x = 2.0 * rng.uniform() - 0.5;
      const int label = static_cast<int>(pts.size() / dim);
      pts.insert(pts.end(), p.begin(), p.end());
      REQUIRE(hull->add(p, label).ok());
    }
    INFO("dim " << dim);
    check_hull(*hull, pts, dim);
    CHECK(hull->rebuilds() == 0);
    // Same facet count as a hull built from scratch.
    Result<FeatureHull> fresh = FeatureHull::build(dim, pts, iota(pts.size() / dim));
    REQUIRE(fresh.ok());
    CHECK(fresh->num_vertices() == hull->num_vertices());
  }
}

TEST_CASE("an interior point is not added and leaves the facets alone", "[learn][hull]") {
  const std::vector<double> pts = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  Result<FeatureHull> hull = FeatureHull::build(3, pts, iota(4));
  REQUIRE(hull.ok());
  std::set<uint64_t> before;
  hull->for_each_facet([&](const FeatureHull::FacetView& f) { before.insert(f.id); });
  Result<bool> added = hull->add(std::vector<double>{0.1, 0.1, 0.1}, 4);
  REQUIRE(added.ok());
  CHECK(!*added);
  std::set<uint64_t> after;
  hull->for_each_facet([&](const FeatureHull::FacetView& f) { after.insert(f.id); });
  CHECK(before == after);
}

TEST_CASE("a facet the new point does not see keeps its id", "[learn][hull]") {
  const std::vector<double> pts = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  Result<FeatureHull> hull = FeatureHull::build(3, pts, iota(4));
  REQUIRE(hull.ok());
  uint64_t bottom = 0;  // the z = 0 face
  hull->for_each_facet([&](const FeatureHull::FacetView& f) {
    if (f.normal[2] < -0.99) bottom = f.id;
  });
  REQUIRE(bottom != 0);
  REQUIRE(hull->add(std::vector<double>{1, 1, 1}, 4).ok());
  bool found = false;
  hull->for_each_facet([&](const FeatureHull::FacetView& f) { found |= f.id == bottom; });
  CHECK(found);
}

TEST_CASE("coplanar and duplicate points are merged, not an error", "[learn][hull]") {
  // A cube's corners, face centers and repeated corners: all facets are squares.
  std::vector<double> pts;
  for (int i = 0; i < 8; ++i) {
    for (int k = 0; k < 3; ++k) pts.push_back((i >> k) & 1);
  }
  for (int k = 0; k < 3; ++k) {
    for (double side : {0.0, 1.0}) {
      for (int j = 0; j < 3; ++j) pts.push_back(j == k ? side : 0.5);
    }
  }
  pts.insert(pts.end(), pts.begin(), pts.begin() + 9);  // three duplicate corners
  Result<FeatureHull> hull = FeatureHull::build(3, pts, iota(pts.size() / 3));
  REQUIRE(hull.ok());
  check_hull(*hull, pts, 3);
  CHECK(hull->num_facets() == 6);
  // Adding a point on a face plane changes nothing.
  Result<bool> on_face = hull->add(std::vector<double>{0.25, 0.75, 1.0}, 99);
  REQUIRE(on_face.ok());
  CHECK(!*on_face);
  CHECK(hull->num_facets() == 6);
}

TEST_CASE("one-dimensional hulls are the two extremes", "[learn][hull]") {
  const std::vector<double> pts = {0.5, -1.0, 2.0, 0.0};
  Result<FeatureHull> hull = FeatureHull::build(1, pts, iota(4));
  REQUIRE(hull.ok());
  std::vector<Plane> ps = planes(*hull);
  REQUIRE(ps.size() == 2);
  std::sort(ps.begin(), ps.end(),
            [](const Plane& a, const Plane& b) { return a.normal[0] < b.normal[0]; });
  CHECK(ps[0].offset == 1.0);  // -x <= 1
  CHECK(ps[0].labels == std::vector<int>{1});
  CHECK(ps[1].offset == 2.0);
  CHECK(ps[1].labels == std::vector<int>{2});
  Result<bool> grown = hull->add(std::vector<double>{3.0}, 7);
  REQUIRE(grown.ok());
  CHECK(*grown);
  CHECK(!*hull->add(std::vector<double>{1.0}, 8));
}

TEST_CASE("hull input errors are reported, not fatal", "[learn][hull]") {
  SECTION("too few points") {
    Result<FeatureHull> h = FeatureHull::build(3, std::vector<double>{0, 0, 0, 1, 1, 1}, iota(2));
    REQUIRE(!h.ok());
    CHECK(h.error().find("needs at least 4 points") != std::string::npos);
  }
  SECTION("points spanning fewer dimensions than asked") {
    // Collinear points in 2-D: Qhull finds no 2-D simplex and reports it; the fallback joggles
    // ("QJ") into a thin triangle. (The learner never asks for this: it builds hulls in the
    // points' own affine span.)
    const std::vector<double> pts = {0, 0, 1, 1, 2, 2, 3, 3};
    Result<FeatureHull> h = FeatureHull::build(2, pts, iota(4));
    REQUIRE(h.ok());
    CHECK(h->joggled());
    CHECK(h->options().find("QJ") != std::string::npos);
  }
  SECTION("NaN") {
    Result<FeatureHull> h =
        FeatureHull::build(2, std::vector<double>{0, 0, 1, 0, 0, std::nan("")}, iota(3));
    REQUIRE(!h.ok());
    CHECK(h.error().find("not finite") != std::string::npos);
  }
}

namespace {

// A caller's mirror of the hull, kept from take_changes() alone.
struct Mirror {
  std::map<uint64_t, std::vector<int>> facets;  // id -> sorted labels
  void apply(FeatureHull::Changes c) {
    if (c.reset) facets.clear();
    for (uint64_t id : c.removed) REQUIRE(facets.erase(id) == 1);
    for (size_t i = 0; i < c.added.size(); ++i) {
      std::vector<int> labels(c.added.labels(i).begin(), c.added.labels(i).end());
      std::sort(labels.begin(), labels.end());
      REQUIRE(facets.emplace(c.added.id(i), labels).second);
    }
    for (size_t i = 0; i < c.modified.size(); ++i) {
      std::vector<int> labels(c.modified.labels(i).begin(), c.modified.labels(i).end());
      std::sort(labels.begin(), labels.end());
      REQUIRE(facets.count(c.modified.id(i)) == 1);
      facets[c.modified.id(i)] = labels;
    }
  }
};

std::map<uint64_t, std::vector<int>> scan(const FeatureHull& hull) {
  std::map<uint64_t, std::vector<int>> out;
  std::vector<int> labels;
  hull.for_each_facet([&](const FeatureHull::FacetView& f) {
    hull.vertex_labels(f, labels);
    std::sort(labels.begin(), labels.end());
    out[f.id] = labels;
  });
  return out;
}

}  // namespace

TEST_CASE("the change log reproduces the facets after every insertion", "[learn][hull]") {
  for (int dim = 1; dim <= 7; ++dim) {
    for (int lattice = 0; lattice < 2; ++lattice) {
      // lattice = 1: coordinates on a coarse grid, so coplanar points and merges are common.
      SplitMix64 rng(100 + static_cast<uint64_t>(dim));
      auto coordinate = [&]() {
        const double x = rng.uniform();
        return lattice ? std::round(x * 3.0) / 3.0 : x;
      };
      std::vector<double> pts;
      std::vector<int> labels;
      // A simplex first, so the build succeeds, then random points.
      for (int i = 0; i <= dim; ++i) {
        for (int k = 0; k < dim; ++k) pts.push_back(i == k + 1 ? 1.0 : 0.0);
        labels.push_back(i);
      }
      Result<FeatureHull> hull = FeatureHull::build(dim, pts, labels);
      REQUIRE(hull.ok());
      Mirror mirror;
      mirror.apply(hull->take_changes());
      CHECK(mirror.facets == scan(*hull));
      for (int i = 0; i < 60; ++i) {
        std::vector<double> p(dim);
        for (double& x : p) x = 2.0 * coordinate() - 0.5;
        REQUIRE(hull->add(p, dim + 1 + i).ok());
        mirror.apply(hull->take_changes());
        INFO("dim " << dim << " lattice " << lattice << " insertion " << i);
        REQUIRE(mirror.facets == scan(*hull));
      }
      INFO("dim " << dim << " lattice " << lattice << ": rescans " << hull->rescans());
      if (!lattice) CHECK(hull->rescans() == 0);  // general position: tracked exactly
    }
  }
}
