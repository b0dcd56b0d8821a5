#include "core/mdp/grid_world.h"

#include <fstream>

namespace styleirl {

namespace {
constexpr int kDr[5] = {0, -1, 0, 1, 0};
constexpr int kDc[5] = {0, 0, 1, 0, -1};
constexpr char kSymbols[5] = {'o', '^', '>', 'v', '<'};
}  // namespace

Result<GridWorld> make_grid_world(const std::vector<std::string>& rows, double gamma) {
  if (rows.empty()) return Error{"the map has no rows"};
  struct {
    int width, height;
    std::vector<int> state_of_cell, cell_of_state;
  } g{static_cast<int>(rows[0].size()), static_cast<int>(rows.size()), {}, {}};
  if (g.width == 0) return Error{"the map's first row is empty"};
  g.state_of_cell.assign(static_cast<size_t>(g.width * g.height), -1);
  for (int r = 0; r < g.height; ++r) {
    if (static_cast<int>(rows[r].size()) != g.width) {
      return Error{"map row " + std::to_string(r + 1) + " has " + std::to_string(rows[r].size()) +
                   " cells, the first row has " + std::to_string(g.width)};
    }
    for (int c = 0; c < g.width; ++c) {
      const char ch = rows[r][c];
      if (ch != '.' && ch != '~' && ch != 'G' && ch != 'S' && ch != '#') {
        return Error{"map row " + std::to_string(r + 1) + ", column " + std::to_string(c + 1) +
                     ": unknown cell '" + std::string(1, ch) + "' (use . ~ G S #)"};
      }
      if (ch == '#') continue;
      g.state_of_cell[r * g.width + c] = static_cast<int>(g.cell_of_state.size());
      g.cell_of_state.push_back(r * g.width + c);
    }
  }
  MdpBuilder b(kGridWorldFeatures);
  b.set_gamma(gamma);
  for (const int cell : g.cell_of_state) {
    const int r = cell / g.width, c = cell % g.width;
    b.add_state();
    if (rows[r][c] == 'S') b.add_start_state(g.state_of_cell[cell]);
    for (int a = 0; a < 5; ++a) {
      const int nr = r + kDr[a], nc = c + kDc[a];
      if (nr < 0 || nr >= g.height || nc < 0 || nc >= g.width || rows[nr][nc] == '#') continue;
      const char to = rows[nr][nc];
      const float phi[3] = {a == 0 ? 0.f : 1.f, to == '~' ? 1.f : 0.f, to == 'G' ? 1.f : 0.f};
      b.add_action(g.state_of_cell[nr * g.width + nc], phi);
    }
  }
  Result<Mdp> mdp = b.build();
  if (!mdp) return Error{"the map: " + mdp.error()};
  return GridWorld{g.width,
                   g.height,
                   rows,
                   std::move(g.state_of_cell),
                   std::move(g.cell_of_state),
                   std::move(mdp).value()};
}

Result<std::vector<std::string>> read_grid_map(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Error{"cannot open map " + path};
  std::vector<std::string> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == ';') continue;
    rows.push_back(line);
  }
  if (rows.empty()) return Error{path + ": the map has no rows"};
  return rows;
}

char grid_action_symbol(const GridWorld& world, StateId s, int action) {
  const int cell = world.cell_of_state[s];
  const int to = world.cell_of_state[world.mdp.next(world.mdp.first_edge(s) + action)];
  const int dr = to / world.width - cell / world.width, dc = to % world.width - cell % world.width;
  for (int a = 0; a < 5; ++a) {
    if (kDr[a] == dr && kDc[a] == dc) return kSymbols[a];
  }
  return '?';
}

}  // namespace styleirl
