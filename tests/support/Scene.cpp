#include "Scene.hpp"
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace holdfast::test {

std::unique_ptr<Simulation> Scene(const std::string &options, bool run, MPI_Comm comm) {
  if (PetscOptionsClear(NULL)) throw std::runtime_error("PetscOptionsClear failed");
  if (PetscOptionsInsertString(NULL, (options + " -holdfast_quiet").c_str()))
    throw std::runtime_error("bad options: " + options);
  auto sim = std::make_unique<Simulation>();
  if (sim->setUp(comm)) throw std::runtime_error("setUp failed: " + options);
  if (run && sim->run()) throw std::runtime_error("run failed: " + options);
  return sim;
}

double Order(double coarse, double fine, double ratio) {
  return std::log(coarse / fine) / std::log(ratio);
}

double SeriesValue(const std::string &dir, const std::string &column, int row) {
  std::ifstream in(dir + "/series.csv");
  if (!in) throw std::runtime_error("no series.csv in " + dir);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream hs(line);
  for (std::string s; std::getline(hs, s, ',');) names.push_back(s);
  int col = -1;
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == column) col = (int)i;
  if (col < 0) throw std::runtime_error("no column " + column);
  std::vector<double> values;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::string s;
    for (int i = 0; i <= col; ++i) std::getline(ls, s, ',');
    values.push_back(std::stod(s));
  }
  return row < 0 ? values.at(values.size() + row) : values.at(row);
}

} // namespace holdfast::test
