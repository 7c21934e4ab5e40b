// Reference A* for scripts/bench_planners.py: the rules of robot_nav's `astar` planner
// written plainly in C++17 with std::priority_queue, to compare speeds like for like.
//
// Rules: 8-connected grid, a straight step costs 1 and a diagonal sqrt(2), no corner
// cutting (a diagonal step needs both cells beside it free), octile heuristic, open list
// ordered on (f, -g) (lowest f first, deeper node first on ties) with lazy deletion, a
// closed node reopened when reached more cheaply by more than 1e-9.
//
// Input (text, from the benchmark): "rows cols", then `rows` lines of '0'/'1' (1 =
// traversable; row r of the file is grid row r), then "count" and `count` lines
// "start goal" with cells as flat indices row * cols + col.
// Usage: astar_reference INPUT REPEATS
// Output: one line "problem INDEX EXPANSIONS LENGTH" per problem (from the first
// repeat), then one line "time REPEAT INDEX SECONDS" per search, timed with
// std::chrono::steady_clock around the search alone (state reset and path included).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <queue>
#include <string>
#include <vector>

namespace {

constexpr double kSqrt2 = 1.4142135623730951;
constexpr double kCostEpsilon = 1e-9;
constexpr int kDrows[8] = {0, 1, 0, -1, 1, 1, -1, -1};
constexpr int kDcols[8] = {1, 0, -1, 0, 1, -1, 1, -1};

struct Entry {
    double f;
    double g;
    int32_t node;
};

struct Lower {  // true when a comes out after b: higher f, or equal f and lower g
    bool operator()(const Entry& a, const Entry& b) const {
        return a.f > b.f || (a.f == b.f && a.g < b.g);
    }
};

struct Result {
    long expansions;
    double length;
};

class Search {
   public:
    Search(int rows, int cols, const std::vector<uint8_t>& free_cells)
        : rows_(rows), cols_(cols), width_(cols + 2) {
        const size_t cells = static_cast<size_t>(rows + 2) * width_;
        passable_.assign(cells, 0);
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < cols; ++c)
                passable_[(r + 1) * width_ + c + 1] = free_cells[static_cast<size_t>(r) * cols + c];
        best_g_.assign(cells, 0.0);
        stamp_.assign(cells, 0);
        parent_.assign(cells, 0);
        for (int d = 0; d < 8; ++d) offsets_[d] = kDrows[d] * width_ + kDcols[d];
    }

    // A* from start to goal (flat unpadded cells); length -1 when there is no path.
    Result run(int start, int goal) {
        generation_ += 2;  // stamp == generation: open, generation + 1: closed
        const uint32_t open_mark = generation_, closed_mark = generation_ + 1;
        const int start_p = (start / cols_ + 1) * width_ + start % cols_ + 1;
        const int goal_p = (goal / cols_ + 1) * width_ + goal % cols_ + 1;
        const int goal_row = goal / cols_, goal_col = goal % cols_;
        std::priority_queue<Entry, std::vector<Entry>, Lower> open;
        best_g_[start_p] = 0.0;
        stamp_[start_p] = open_mark;
        open.push({octile(start / cols_, start % cols_, goal_row, goal_col), 0.0, start_p});
        long expansions = 0;
        while (!open.empty()) {
            const Entry top = open.top();
            open.pop();
            const int node = top.node;
            if (stamp_[node] != open_mark || top.g != best_g_[node]) continue;
            stamp_[node] = closed_mark;
            ++expansions;
            if (node == goal_p) return {expansions, trace(start_p, goal_p)};
            const int row = node / width_ - 1, col = node % width_ - 1;
            for (int d = 0; d < 8; ++d) {
                const int next = node + offsets_[d];
                if (!passable_[next]) continue;
                double step = 1.0;
                if (d >= 4) {
                    if (!passable_[node + kDrows[d] * width_] || !passable_[node + kDcols[d]]) continue;
                    step = kSqrt2;
                }
                const double g = top.g + step;
                if (stamp_[next] >= open_mark && g >= best_g_[next] - kCostEpsilon) continue;
                best_g_[next] = g;
                parent_[next] = static_cast<uint8_t>(d);
                stamp_[next] = open_mark;
                open.push({g + octile(row + kDrows[d], col + kDcols[d], goal_row, goal_col), g, next});
            }
        }
        return {expansions, -1.0};
    }

   private:
    static double octile(int row, int col, int goal_row, int goal_col) {
        const int drow = std::abs(row - goal_row), dcol = std::abs(col - goal_col);
        return std::max(drow, dcol) + (kSqrt2 - 1.0) * std::min(drow, dcol);
    }

    double trace(int start_p, int goal_p) const {
        long straight = 0, diagonal = 0;
        for (int node = goal_p; node != start_p; node -= offsets_[parent_[node]])
            (parent_[node] >= 4 ? diagonal : straight) += 1;
        return static_cast<double>(straight) + diagonal * kSqrt2;
    }

    int rows_, cols_, width_;
    int offsets_[8];
    uint32_t generation_ = 0;
    std::vector<uint8_t> passable_;
    std::vector<double> best_g_;
    std::vector<uint32_t> stamp_;
    std::vector<uint8_t> parent_;
};

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: astar_reference INPUT REPEATS\n";
        return 2;
    }
    std::ifstream input(argv[1]);
    int rows = 0, cols = 0;
    if (!(input >> rows >> cols) || rows <= 0 || cols <= 0) {
        std::cerr << argv[1] << ": expected 'rows cols' first\n";
        return 2;
    }
    std::vector<uint8_t> free_cells(static_cast<size_t>(rows) * cols);
    for (int r = 0; r < rows; ++r) {
        std::string line;
        if (!(input >> line) || static_cast<int>(line.size()) != cols) {
            std::cerr << argv[1] << ": grid row " << r << " is missing or not " << cols << " wide\n";
            return 2;
        }
        for (int c = 0; c < cols; ++c) free_cells[static_cast<size_t>(r) * cols + c] = line[c] == '1';
    }
    int count = 0;
    input >> count;
    std::vector<int> starts(count), goals(count);
    for (int i = 0; i < count; ++i) input >> starts[i] >> goals[i];
    if (!input) {
        std::cerr << argv[1] << ": expected " << count << " 'start goal' lines\n";
        return 2;
    }
    const int repeats = std::atoi(argv[2]);
    Search search(rows, cols, free_cells);
    search.run(starts[0], goals[0]);  // warm the caches, as the Python side does
    std::vector<Result> first(count);
    std::vector<double> seconds(static_cast<size_t>(repeats) * count);
    for (int repeat = 0; repeat < repeats; ++repeat) {
        for (int i = 0; i < count; ++i) {
            const auto begin = std::chrono::steady_clock::now();
            const Result result = search.run(starts[i], goals[i]);
            const auto end = std::chrono::steady_clock::now();
            seconds[static_cast<size_t>(repeat) * count + i] = std::chrono::duration<double>(end - begin).count();
            if (repeat == 0) first[i] = result;
        }
    }
    for (int i = 0; i < count; ++i) std::printf("problem %d %ld %.17g\n", i, first[i].expansions, first[i].length);
    for (int repeat = 0; repeat < repeats; ++repeat)
        for (int i = 0; i < count; ++i)
            std::printf("time %d %d %.9e\n", repeat, i, seconds[static_cast<size_t>(repeat) * count + i]);
    return 0;
}
