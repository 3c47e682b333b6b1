// Bodies in the box (framework/bodies, Domain): Lees-Edwards crossings keep
// the velocity relative to the imposed shear continuous; nearest images and
// the neighbour list agree with brute force in periodic and sheared boxes.
#include <catch2/catch.hpp>

#include <random>
#include <set>

#include "framework/bodies/NeighbourList.hpp"
#include "framework/core/Domain.hpp"

using namespace oobleck;

namespace {
const std::array<std::string, 3> kSheared{"periodic", "lees_edwards", "periodic"};
}

TEST_CASE("crossing a Lees-Edwards plane shifts x and u_x and keeps the peculiar velocity", "[bodies]") {
  const Domain d({20, 10, 8}, kSheared, 0.01, 3.0);  // U = 0.1, offset 3 + 0.1 t
  const double t = 25.0;                             // offset 5.5
  Eigen::Vector3d x(4.0, 10.2, 1.0), v(0.06, 0.0, 0.0);
  const double peculiar_before = v.x() - d.shear_velocity(x.y());
  d.wrap(x, v, t);
  CHECK(x.y() == Approx(0.2));
  CHECK(x.x() == Approx(4.0 - 5.5 + 20.0));
  CHECK(v.x() == Approx(0.06 - 0.1));
  CHECK(v.x() - d.shear_velocity(x.y()) == Approx(peculiar_before));
  d.wrap(x, v, t);  // already inside: unchanged
  CHECK(x.y() == Approx(0.2));
}

TEST_CASE("nearest images across a Lees-Edwards plane carry the plane velocity", "[bodies]") {
  const Domain d({20, 10, 8}, kSheared, 0.01, 0.0);
  const double t = 30.0;  // offset 3
  Eigen::Vector3d shift;
  // b just above the top plane's image of a point near the bottom.
  const Eigen::Vector3d a(5.0, 9.5, 2.0), b(2.5, 0.5, 2.0);
  const Eigen::Vector3d s = d.separation(a, b, t, &shift);
  // b's image above sits at (2.5 + 3, 10.5): separation (0.5, 1.0, 0), moving at +U.
  CHECK(s.x() == Approx(0.5));
  CHECK(s.y() == Approx(1.0));
  CHECK(shift.x() == Approx(0.1));
  Eigen::Vector3d back;
  const Eigen::Vector3d r = d.separation(b, a, t, &back);
  CHECK((r + s).norm() < 1e-12);
  CHECK(back.x() == Approx(-0.1));
}

TEST_CASE("the neighbour list finds exactly the brute-force pairs", "[bodies]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // Boxes of many cells, and thin ones of one or two cells along an axis
  // (where the cell scan meets a cell more than once).
  for (const std::array<int, 3> box : {std::array<int, 3>{40, 36, 30}, {40, 6, 30}, {7, 36, 30}, {40, 36, 10}})
    for (const auto& boundaries :
         {std::array<std::string, 3>{"periodic", "periodic", "periodic"}, kSheared,
          std::array<std::string, 3>{"periodic", "walls", "periodic"}}) {
      const Domain d(box, boundaries, boundaries[1] == "lees_edwards" ? 0.003 : 0.0, 7.3);
      bodies::Bodies b;
      for (int i = 0; i < 300; ++i) {
        bodies::BodyState s;
        s.position = {u(rng) * box[0], 1.5 + u(rng) * (box[1] - 3), u(rng) * box[2]};
        b.add(bodies::Shape::sphere(0.8 + 0.7 * u(rng)), 1.0, s);
      }
      for (const double t : {0.0, 1234.5}) {
        bodies::NeighbourList list(0.4, 0.6);
        list.build(b, d, t);
        std::set<std::pair<int, int>> found(list.pairs().begin(), list.pairs().end());
        std::set<std::pair<int, int>> expected;
        for (int i = 0; i < 300; ++i)
          for (int j = i + 1; j < 300; ++j) {
            const double gap =
                d.separation(b.sphere_position[i], b.sphere_position[j], t).norm() - b.radius[i] - b.radius[j];
            if (gap < 1.0) expected.emplace(i, j);
          }
        INFO("box " << box[0] << " x " << box[1] << " x " << box[2] << ", boundary y " << boundaries[1]
                    << ", t = " << t);
        CHECK(found == expected);
        CHECK(list.pairs().size() == found.size());  // no duplicates
      }
    }
}

TEST_CASE("the neighbour list asks for a rebuild after half a skin of motion or of shear drift", "[bodies]") {
  const Domain d({40, 40, 40}, kSheared, 0.001, 0.0);  // U = 0.04
  bodies::Bodies b;
  bodies::BodyState s;
  s.position = {10, 10, 10};
  b.add(bodies::Shape::sphere(1.0), 1.0, s);
  s.position = {13, 10, 10};
  b.add(bodies::Shape::sphere(1.0), 1.0, s);
  bodies::NeighbourList list(0.5, 1.0);
  list.build(b, d, 0.0);
  CHECK_FALSE(list.needs_rebuild(b, d, 0.0));
  b.position[0].x() += 0.4;
  b.update_sphere_positions();
  CHECK_FALSE(list.needs_rebuild(b, d, 0.0));
  b.position[0].x() += 0.2;  // 0.6 > skin / 2
  b.update_sphere_positions();
  CHECK(list.needs_rebuild(b, d, 0.0));
  list.build(b, d, 0.0);
  CHECK(list.needs_rebuild(b, d, 30.0));  // the image offset drifted by 1.2 > skin
}

TEST_CASE("reordering bodies carries every array and keeps each body's spheres together", "[bodies]") {
  bodies::Bodies b;
  bodies::Shape pair;  // a two-sphere clump
  pair.offsets = {Eigen::Vector3d(-0.5, 0, 0), Eigen::Vector3d(0.5, 0, 0)};
  pair.radii = {1.0, 1.5};
  pair.volume = 10.0;
  pair.inertia = Eigen::Vector3d(1, 2, 3);
  for (int k = 0; k < 3; ++k) {
    bodies::BodyState s;
    s.position = Eigen::Vector3d(k, 0, 10.0 - k);
    s.velocity = Eigen::Vector3d(0, k, 0);
    if (k == 1)
      b.add(pair, 2.0, s);
    else
      b.add(bodies::Shape::sphere(1.0 + k), 1.0, s);
  }
  b.reorder({2, 0, 1});
  CHECK(b.id == std::vector<std::int64_t>{2, 0, 1});
  CHECK(b.position[0].x() == 2.0);
  CHECK(b.velocity[2].y() == 1.0);
  CHECK(b.mass[2] == 20.0);
  CHECK(b.number_of_spheres == std::vector<int>{1, 1, 2});
  CHECK(b.first_sphere == std::vector<int>{0, 1, 2});
  CHECK(b.body == std::vector<int>{0, 1, 2, 2});
  CHECK(b.radius == std::vector<double>{3.0, 1.0, 1.0, 1.5});
  for (std::size_t s = 0; s < b.sphere_count(); ++s) {  // the cached world positions moved with their bodies
    const auto owner = static_cast<std::size_t>(b.body[s]);
    CHECK((b.sphere_position[s] - (b.position[owner] + b.offset[s])).norm() < 1e-12);
  }
  CHECK_THROWS_AS(b.reorder({0, 0, 1}), std::invalid_argument);
  CHECK_THROWS_AS(b.reorder({0, 1}), std::invalid_argument);
}
