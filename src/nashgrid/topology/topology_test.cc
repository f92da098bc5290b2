// Neighbours on every topology, checked against hand-drawn maps.
#include "nashgrid/topology/topology.h"

#include <gtest/gtest.h>

namespace nashgrid {
namespace {

std::string go(const Topology& t, const std::string& from, const std::string& move) {
  int c = *t.find_cell(from);
  int n = t.neighbour(c, *t.find_move(move));
  return n == Topology::kNone ? "-" : t.cell(n).label;
}

// 3x3, labelled like Hu and Wellman:   6 7 8 / 3 4 5 / 0 1 2   (row 0 at the top).
Topology hw_grid(bool diagonals) {
  std::vector<Cell> cells;
  const char* rows[3][3] = {{"6", "7", "8"}, {"3", "4", "5"}, {"0", "1", "2"}};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) cells.push_back({rows[r][c], {c, r, 0}, false});
  return Topology::square(cells, diagonals);
}

TEST(SquareGrid, FourNeighbours) {
  auto t = hw_grid(false);
  EXPECT_EQ(t.move_names(), (std::vector<std::string>{"Up", "Down", "Left", "Right"}));
  EXPECT_EQ(go(t, "4", "Up"), "7");
  EXPECT_EQ(go(t, "4", "Down"), "1");
  EXPECT_EQ(go(t, "4", "Left"), "3");
  EXPECT_EQ(go(t, "4", "Right"), "5");
  EXPECT_EQ(go(t, "0", "Down"), "-");
  EXPECT_EQ(go(t, "0", "Left"), "-");
  EXPECT_EQ(go(t, "0", "Up"), "3");
  EXPECT_EQ(go(t, "8", "Up"), "-");
  EXPECT_EQ(go(t, "8", "Right"), "-");
  EXPECT_EQ(go(t, "2", "Left"), "1");
}

TEST(SquareGrid, EightNeighboursAddDiagonals) {
  auto t = hw_grid(true);
  ASSERT_EQ(t.num_moves(), 8);
  EXPECT_EQ(go(t, "4", "UpLeft"), "6");
  EXPECT_EQ(go(t, "4", "UpRight"), "8");
  EXPECT_EQ(go(t, "4", "DownLeft"), "0");
  EXPECT_EQ(go(t, "4", "DownRight"), "2");
  EXPECT_EQ(go(t, "0", "DownLeft"), "-");
  EXPECT_EQ(go(t, "0", "UpRight"), "4");
}

TEST(SquareGrid, ObstaclesAreNeverEntered) {
  auto t = hw_grid(false);
  t.set_blocked(*t.find_cell("4"), true);
  EXPECT_EQ(go(t, "1", "Up"), "-");
  EXPECT_EQ(go(t, "3", "Right"), "-");
  EXPECT_EQ(go(t, "0", "Up"), "3");
  auto reach = t.reachable_from(*t.find_cell("0"));
  EXPECT_FALSE(reach[*t.find_cell("4")]);
  EXPECT_TRUE(reach[*t.find_cell("8")]);  // around the ring
  // Block 1 and 3 as well: 0 is cut off.
  t.set_blocked(*t.find_cell("1"), true);
  t.set_blocked(*t.find_cell("3"), true);
  reach = t.reachable_from(*t.find_cell("0"));
  EXPECT_EQ(std::count(reach.begin(), reach.end(), true), 1);
}

// The paper's seven-hexagon flower in doubled coordinates (column, row), row 0 at the top;
// a hexagon sits where column + row is even:
//      . . 7 .         7 = (2,0)
//      . 5 . 6         5 = (1,1)  6 = (3,1)
//      . . 4 .         4 = (2,2)
//      . 2 . 3         2 = (1,3)  3 = (3,3)
//      . . 1 .         1 = (2,4)
Topology flower() {
  return Topology::hex({{"1", {2, 4, 0}, false},
                        {"2", {1, 3, 0}, false},
                        {"3", {3, 3, 0}, false},
                        {"4", {2, 2, 0}, false},
                        {"5", {1, 1, 0}, false},
                        {"6", {3, 1, 0}, false},
                        {"7", {2, 0, 0}, false}});
}

TEST(HexGrid, FlowerAroundTheCentre) {
  auto t = flower();
  EXPECT_EQ(t.move_names(), (std::vector<std::string>{"N", "S", "NE", "NW", "SE", "SW"}));
  EXPECT_EQ(go(t, "4", "N"), "7");
  EXPECT_EQ(go(t, "4", "S"), "1");
  EXPECT_EQ(go(t, "4", "NW"), "5");
  EXPECT_EQ(go(t, "4", "SW"), "2");
  EXPECT_EQ(go(t, "4", "NE"), "6");
  EXPECT_EQ(go(t, "4", "SE"), "3");
}

TEST(HexGrid, OuterRingAdjacencies) {
  auto t = flower();
  EXPECT_EQ(go(t, "2", "N"), "5");
  EXPECT_EQ(go(t, "5", "S"), "2");
  EXPECT_EQ(go(t, "5", "NE"), "7");
  EXPECT_EQ(go(t, "6", "NW"), "7");
  EXPECT_EQ(go(t, "3", "N"), "6");
  EXPECT_EQ(go(t, "2", "SE"), "1");
  EXPECT_EQ(go(t, "3", "SW"), "1");
  EXPECT_EQ(go(t, "5", "SE"), "4");
  EXPECT_EQ(go(t, "2", "NE"), "4");
  // Off the flower.
  EXPECT_EQ(go(t, "7", "N"), "-");
  EXPECT_EQ(go(t, "7", "NE"), "-");
  EXPECT_EQ(go(t, "5", "NW"), "-");
  EXPECT_EQ(go(t, "1", "S"), "-");
  EXPECT_EQ(go(t, "2", "SW"), "-");
  // Every hexagon but the centre has exactly three neighbours; the centre six.
  for (int c = 0; c < t.num_cells(); ++c) {
    int k = 0;
    for (int m = 0; m < t.num_moves(); ++m) k += t.neighbour(c, m) != Topology::kNone ? 1 : 0;
    EXPECT_EQ(k, t.cell(c).label == "4" ? 6 : 3) << t.cell(c).label;
  }
}

TEST(HexGrid, MovesAreReversible) {
  auto t = flower();
  const std::pair<const char*, const char*> opposite[] = {{"N", "S"}, {"NE", "SW"}, {"NW", "SE"}};
  for (int c = 0; c < t.num_cells(); ++c)
    for (auto [a, b] : opposite) {
      int n = t.neighbour(c, *t.find_move(a));
      if (n != Topology::kNone) {
        EXPECT_EQ(t.neighbour(n, *t.find_move(b)), c);
      }
    }
}

// Paper-1's voxels: label 1 + x + 2y + 4z.
Topology cube() {
  std::vector<Cell> cells;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x) cells.push_back({std::to_string(1 + x + 2 * y + 4 * z), {x, y, z}, false});
  return Topology::voxel(cells);
}

TEST(VoxelGrid, PaperOneCube) {
  auto t = cube();
  EXPECT_EQ(t.move_names(), (std::vector<std::string>{"Up", "Down", "Left", "Right", "Forth", "Back"}));
  // 8 = (1,1,1): Left 7, Back 6, Down 4; Up, Right, Forth leave the block.
  EXPECT_EQ(go(t, "8", "Left"), "7");
  EXPECT_EQ(go(t, "8", "Back"), "6");
  EXPECT_EQ(go(t, "8", "Down"), "4");
  EXPECT_EQ(go(t, "8", "Up"), "-");
  EXPECT_EQ(go(t, "8", "Right"), "-");
  EXPECT_EQ(go(t, "8", "Forth"), "-");
  // 5 = (0,0,1): Right 6, Forth 7, Down 1.
  EXPECT_EQ(go(t, "5", "Right"), "6");
  EXPECT_EQ(go(t, "5", "Forth"), "7");
  EXPECT_EQ(go(t, "5", "Down"), "1");
  EXPECT_EQ(go(t, "5", "Left"), "-");
  EXPECT_EQ(go(t, "5", "Back"), "-");
  EXPECT_EQ(go(t, "1", "Up"), "5");
  // Every voxel of a 2x2x2 block has exactly three neighbours.
  for (int c = 0; c < t.num_cells(); ++c) {
    int k = 0;
    for (int m = 0; m < t.num_moves(); ++m) k += t.neighbour(c, m) != Topology::kNone ? 1 : 0;
    EXPECT_EQ(k, 3);
  }
}

TEST(Graph, ExplicitMoves) {
  // a -E-> b -E-> c, and back W; c has a one-way Jump to a.
  auto t = Topology::graph({{"a", {0, 0, 0}, false}, {"b", {1, 0, 0}, false}, {"c", {2, 0, 0}, false}},
                           {"E", "W", "Jump"}, {{1, -1, -1}, {2, 0, -1}, {-1, 1, 0}});
  EXPECT_EQ(go(t, "a", "E"), "b");
  EXPECT_EQ(go(t, "a", "W"), "-");
  EXPECT_EQ(go(t, "b", "W"), "a");
  EXPECT_EQ(go(t, "c", "Jump"), "a");
  EXPECT_EQ(go(t, "a", "Jump"), "-");
  EXPECT_EQ(t.kind(), TopologyKind::kGraph);
  EXPECT_THROW(Topology::graph({{"a", {}, false}}, {"E"}, {{5}}), std::exception);
}

TEST(HexGrid, RefusesOddDoubledCoordinates) {
  EXPECT_THROW(Topology::hex({{"a", {1, 0, 0}, false}}), std::exception);
}

}  // namespace
}  // namespace nashgrid
