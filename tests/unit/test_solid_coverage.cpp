// The coverage of lattice cells by solids (SolidCoverage.hpp): entering
// every solid's covers at once, or moving some solids to new cells at once,
// the cells shared out among threads, gives each cell the same solids and
// weights, and each pack the same solids, as one by one; a cell covered by
// more solids than a record holds is refused either way.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <stdexcept>
#include <vector>

#include "framework/fluid/SolidCoverage.hpp"
#include "tests/support/TestSupport.hpp"

using namespace oobleck::fluid;

namespace {

constexpr std::array<int, 3> kCells = {16, 6, 5};
constexpr std::size_t kStride = 16 * 6 * 5;

SolidCoverage empty_coverage() { return SolidCoverage(kStride, kCells, {true, true, true}, SolidOperator::sc1); }

/// Solid s's covers: random distinct cells in increasing order, random weights.
std::vector<std::vector<CellCover>> random_covers(int solids, std::mt19937& random) {
  std::uniform_int_distribution<int> cell(0, static_cast<int>(kStride) - 1);
  std::uniform_real_distribution<float> weight(0.05f, 0.6f);
  std::vector<std::vector<CellCover>> covers(static_cast<std::size_t>(solids));
  for (auto& of_solid : covers) {
    std::vector<int> cells(60);
    for (int& c : cells) c = cell(random);
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    for (int c : cells) of_solid.push_back({c, weight(random)});
  }
  return covers;
}

/// What the collision sees of a cell: its summed weight and, per solid, its weight.
std::vector<std::pair<std::int32_t, float>> content(const SolidCoverage& coverage, std::size_t cell) {
  if (coverage.weight()[cell] == 0.0f) return {};
  const std::int32_t owner = coverage.owner()[cell];
  if (owner >= 0) return {{owner, coverage.weight()[cell]}};
  const SharedCell& record = coverage.shared(owner);
  std::vector<std::pair<std::int32_t, float>> solids{{-1, coverage.weight()[cell]}};
  for (int k = 0; k < record.count; ++k) solids.emplace_back(record.solid[k], record.weight[k]);
  return solids;
}

/// Runs f on `threads` threads.
template <class F>
void on_threads(int threads, F&& f) {
  const oobleck::test::OpenMPThreads scoped(threads);
  f();
}

void enter_all(SolidCoverage& coverage, const std::vector<std::vector<CellCover>>& covers, int threads) {
  on_threads(threads, [&] {
    coverage.cover_all(covers.size(), [&](std::size_t s) { return std::span<const CellCover>(covers[s]); });
  });
}

/// Checks every cell's content and every pack's solids and weights against the reference.
void check_same(const SolidCoverage& coverage, const SolidCoverage& reference) {
  for (std::size_t cell = 0; cell < kStride; ++cell) CHECK(content(coverage, cell) == content(reference, cell));
  for (std::size_t p = 0; p < kStride / kPackWidth; ++p) {
    const PackSolids &a = coverage.packs()[p], &b = reference.packs()[p];
    CHECK(a.count == b.count);
    CHECK(a.others == b.others);
    CHECK(std::equal(a.solid, a.solid + a.count, b.solid));
    CHECK(std::equal(&a.weight[0][0], &a.weight[0][0] + sizeof a.weight / sizeof(float), &b.weight[0][0]));
  }
}

}  // namespace

TEST_CASE("entering all covers at once, on one thread or three, fills the cells as one by one", "[unit][coupling]") {
  std::mt19937 random(11);
  const auto covers = random_covers(14, random);
  SolidCoverage one_by_one = empty_coverage();
  // One by one in a shuffled solid order: a cell's content must not depend on it.
  std::vector<std::size_t> order(covers.size());
  for (std::size_t s = 0; s < order.size(); ++s) order[s] = s;
  std::shuffle(order.begin(), order.end(), random);
  for (std::size_t s : order)
    for (const CellCover& c : covers[s]) one_by_one.cover(c.cell, static_cast<std::int32_t>(s), c.weight);
  one_by_one.refresh();

  int shared = 0;
  for (int threads : {1, 3}) {
    SolidCoverage at_once = empty_coverage();
    enter_all(at_once, covers, threads);
    at_once.refresh();
    INFO(threads << " threads");
    check_same(at_once, one_by_one);
    for (std::size_t cell = 0; cell < kStride; ++cell)
      shared += at_once.owner()[cell] < 0 && at_once.weight()[cell] > 0.0f;
    // Cleared and entered again, the coverage is the same.
    at_once.clear();
    enter_all(at_once, covers, threads);
    at_once.refresh();
    for (std::size_t cell = 0; cell < kStride; ++cell) CHECK(content(at_once, cell) == content(one_by_one, cell));
  }
  CHECK(shared > 20);  // the random covers did overlap
}

TEST_CASE("moving some solids to new cells at once, on one thread or three, leaves the cells as one by one",
          "[unit][coupling]") {
  std::mt19937 random(5);
  const auto before = random_covers(14, random), after = random_covers(14, random);
  // Solids 1, 4, 5, 9, 12 move; 4 and 9 keep their first ten cells (as a body
  // whose images alone are mapped anew keeps its own) and enter only cells
  // they do not keep.
  const std::vector<std::int32_t> moving = {1, 4, 5, 9, 12};
  auto kept = [](std::int32_t s) { return s == 4 || s == 9 ? std::ptrdiff_t{10} : std::ptrdiff_t{0}; };
  std::vector<std::vector<CellCover>> fresh(before.size());
  for (const std::int32_t s : moving) {
    const auto& old = before[static_cast<std::size_t>(s)];
    for (const CellCover& c : after[static_cast<std::size_t>(s)])
      if (std::none_of(old.begin(), old.begin() + kept(s), [&](const CellCover& k) { return k.cell == c.cell; }))
        fresh[static_cast<std::size_t>(s)].push_back(c);
  }
  auto leaving = [&](std::int32_t s) {
    return std::span<const CellCover>(before[static_cast<std::size_t>(s)]).subspan(static_cast<std::size_t>(kept(s)));
  };
  auto entering = [&](std::int32_t s) { return std::span<const CellCover>(fresh[static_cast<std::size_t>(s)]); };
  SolidCoverage one_by_one = empty_coverage();
  for (std::size_t s = 0; s < before.size(); ++s)
    for (const CellCover& c : before[s]) one_by_one.cover(c.cell, static_cast<std::int32_t>(s), c.weight);
  for (const std::int32_t s : moving) {
    for (const CellCover& c : leaving(s)) one_by_one.uncover(c.cell, s);
    for (const CellCover& c : entering(s)) one_by_one.cover(c.cell, s, c.weight);
  }
  one_by_one.refresh();
  SolidCoverage original = empty_coverage();
  enter_all(original, before, 1);
  original.refresh();

  for (int threads : {1, 3}) {
    INFO(threads << " threads");
    SolidCoverage at_once = empty_coverage();
    enter_all(at_once, before, threads);
    at_once.refresh();
    on_threads(threads, [&] { at_once.replace(moving, leaving, entering); });
    check_same(at_once, one_by_one);  // the packs too, without a refresh() of their own
    // And back: the shared records it freed and took stay consistent.
    on_threads(threads, [&] { at_once.replace(moving, entering, leaving); });
    check_same(at_once, original);
  }
}

TEST_CASE("a cell covered by more solids than a shared record holds is refused", "[unit][coupling]") {
  const int too_many = SharedCell::kMaxSolids + 1;
  const auto cell = static_cast<std::int32_t>(kStride - 3);  // in the last of three threads' cells
  std::vector<std::vector<CellCover>> covers(static_cast<std::size_t>(too_many), {{cell, 0.1f}});
  SolidCoverage at_once = empty_coverage();
  CHECK_THROWS_WITH(enter_all(at_once, covers, 3), Catch::Contains("bodies cover one lattice cell"));
  // Cleared, the same coverage takes covers that fit, on fewer threads than refused them.
  at_once.clear();
  covers.pop_back();
  CHECK_NOTHROW(enter_all(at_once, covers, 1));
  CHECK(at_once.shared(at_once.owner()[cell]).count == SharedCell::kMaxSolids);
  SolidCoverage one_by_one = empty_coverage();
  CHECK_THROWS_WITH(
      [&] {
        for (int s = 0; s < too_many; ++s) one_by_one.cover(cell, s, 0.1f);
      }(),
      Catch::Contains("bodies cover one lattice cell"));
}
