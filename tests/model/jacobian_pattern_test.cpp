// The Jacobian pattern read off the diagrams (engine/model/jacobian_pattern.h). Its facts: a
// derivative outside the pattern of a state does not change, to the last bit, when that state
// is perturbed (the entries left out are exactly zero); the column groups partition the states
// and no two columns of a group share a row; a hand-built chain has the hand-derived pattern;
// a 20,000-state chain is held in storage proportional to its nonzeros.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "engine/model/jacobian_pattern.h"
#include "engine/spec/diagram.h"
#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;

namespace {

bool InColumn(const JacobianPattern& p, int row, int column) {
  const auto& rows = p.rows_of_column[static_cast<std::size_t>(column)];
  return std::binary_search(rows.begin(), rows.end(), row);
}

void RequirePatternHoldsAndGroupsPartition(Model& model) {
  const int n = model.num_states();
  JacobianPattern p = FindJacobianPattern(model);
  REQUIRE(p.size == n);
  RunState state = model.NewRunState(0.0);
  std::vector<double> x = state.x;
  x.push_back(0.0);
  std::vector<double> f(x.size()), g(x.size());
  for (int i = 0; i < n; ++i) x[i] += 0.01 * std::cos(1.0 + i);  // away from special points
  model.Evaluate(state, 0.0, x.data(), f.data());
  for (int j = 0; j < n; ++j) {
    std::vector<double> xp = x;
    xp[j] += 1e-3 * (1.0 + std::abs(x[j]));
    model.Evaluate(state, 0.0, xp.data(), g.data());
    for (int i = 0; i < n; ++i) {
      if (InColumn(p, i, j)) continue;
      INFO("derivative " << i << " changes with state " << j << " outside the pattern");
      REQUIRE((g[i] == f[i] || (std::isnan(g[i]) && std::isnan(f[i]))));
    }
  }
  std::vector<int> group_of(static_cast<std::size_t>(n), -1);
  for (std::size_t k = 0; k < p.groups.size(); ++k)
    for (int j : p.groups[k]) {
      REQUIRE(group_of[static_cast<std::size_t>(j)] == -1);
      group_of[static_cast<std::size_t>(j)] = static_cast<int>(k);
    }
  for (int j = 0; j < n; ++j) REQUIRE(group_of[static_cast<std::size_t>(j)] >= 0);
  for (const auto& group : p.groups)
    for (std::size_t a = 0; a < group.size(); ++a)
      for (std::size_t b = a + 1; b < group.size(); ++b)
        for (int i : p.rows_of_column[static_cast<std::size_t>(group[a])])
          REQUIRE_FALSE(InColumn(p, i, group[b]));
}

}  // namespace

TEST_CASE("the Jacobian pattern holds every dependency of every case in the repository", "[jacobian]") {
  for (const std::string& file : CaseFiles()) {
    INFO(file);
    Case c = LoadCase(file);
    Model model = Link(c);
    RequirePatternHoldsAndGroupsPartition(model);
  }
}

TEST_CASE("the Jacobian pattern of a hand-built chain", "[jacobian]") {
  // x1' = -x1 (through a lag on u = 0), x2' = x1 (integrator), x3' = x2*x2 + x3: rows by hand.
  Model model = LinkDiagramText(DiagramJson(R"(
    {"id": "u", "type": "constant", "out": "U", "unit": "1/s", "value": 0},
    {"id": "1", "type": "lag", "out": "X1", "unit": "1/s", "in": "U", "tau": 1, "initial": 1},
    {"id": "2", "type": "integrator", "out": "X2", "unit": "1", "in": "X1", "initial": 0},
    {"id": "3r", "type": "function", "out": "R3", "unit": "1/s", "expr": "X2*X2/1[s] + X3/1[s]"},
    {"id": "3", "type": "integrator", "out": "X3", "unit": "1", "in": "R3", "initial": 0})"));
  JacobianPattern p = FindJacobianPattern(model);
  auto state_of = [&](const std::string& id) { return BlockById(model, id).state_index(); };
  const int x1 = state_of("1"), x2 = state_of("2"), x3 = state_of("3");
  CHECK(p.rows_of_column[x1] == std::vector<int>{std::min(x1, x2), std::max(x1, x2)});
  std::vector<int> col2{x2, x3};
  std::sort(col2.begin(), col2.end());
  CHECK(p.rows_of_column[x2] == col2);
  CHECK(p.rows_of_column[x3] == std::vector<int>{x3});
  CHECK(p.nonzeros() == 5);
  RequirePatternHoldsAndGroupsPartition(model);
}

TEST_CASE("the Jacobian pattern of a 20,000-state chain is held in proportion to its nonzeros", "[jacobian]") {
  // X0' = (U - X0)/tau, Xk' = (X(k-1) - Xk)/tau: derivative k depends on states k-1 and k, so
  // by hand column j has rows j and j+1 (the last only j), 2n - 1 nonzeros, and the columns
  // fall into two groups, even and odd. The dense bitsets this replaced held n^2 bits
  // (12.5 million integers here); the bound below is a few integers per nonzero and per signal.
  const int n = static_cast<int>(kMaxModelBlocks);
  std::string blocks;
  for (int k = 0; k < n; ++k)
    blocks += std::string(k ? ", " : "") + R"({"id": ")" + std::to_string(k) + R"(", "type": "lag", "out": "X)" +
              std::to_string(k) + R"(", "unit": "1", "in": ")" + (k ? "X" + std::to_string(k - 1) : "U") +
              R"(", "tau": 1, "initial": 0})";
  Model model = LinkDiagramText(DiagramJson(blocks, "", R"({"name": "U", "unit": "1"})"));
  REQUIRE(model.num_states() == n);
  JacobianPattern p = FindJacobianPattern(model);
  CHECK(p.nonzeros() == 2L * n - 1);
  CHECK(p.groups.size() == 2);
  auto state_of = [&](int k) { return BlockById(model, std::to_string(k)).state_index(); };
  for (int k : {0, 1, n / 2, n - 2}) {
    std::vector<int> rows{state_of(k), state_of(k + 1)};
    std::sort(rows.begin(), rows.end());
    CHECK(p.rows_of_column[static_cast<std::size_t>(state_of(k))] == rows);
  }
  CHECK(p.rows_of_column[static_cast<std::size_t>(state_of(n - 1))] == std::vector<int>{state_of(n - 1)});
  const long bound = 8L * (p.nonzeros() + model.num_signals());
  CHECK(p.stored_entries() <= bound);
  CHECK(p.construction_entries <= bound);
}
