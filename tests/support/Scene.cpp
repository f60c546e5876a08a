#include "Scene.hpp"
#include <cstdlib>
#include <algorithm>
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

int FieldOffset(const Simulation &sim, const std::string &field) {
  const Layout &L = const_cast<Simulation &>(sim).physics().layout();
  const int f = L.indexOf(field);
  if (f < 0) throw std::runtime_error("the scene has no field " + field);
  return L.fields[f].offset;
}

void ResidualDerivative(Simulation &sim, double t, double dt, Vec U, Vec Udot, Vec v, Vec D) {
  const double shift = 1.0 / dt, eps = 1e-7;
  Vec Up, Um, Udp, Udm, Fm;
  for (Vec *w : {&Up, &Um, &Udp, &Udm, &Fm}) VecDuplicate(U, w);
  VecWAXPY(Up, eps, v, U);
  VecWAXPY(Um, -eps, v, U);
  VecWAXPY(Udp, shift * eps, v, Udot);
  VecWAXPY(Udm, -shift * eps, v, Udot);
  sim.evaluateResidual(t, dt, Up, Udp, D);
  sim.evaluateResidual(t, dt, Um, Udm, Fm);
  VecAXPY(D, -1.0, Fm);
  VecScale(D, 1.0 / (2 * eps));
  for (Vec *w : {&Up, &Um, &Udp, &Udm, &Fm}) VecDestroy(w);
}

double JacobianError(Simulation &sim) {
  TS ts = sim.ts();
  Vec U = sim.solution(), Udot, V, D, Jv;
  PetscReal t, dt;
  TSGetTime(ts, &t);
  TSGetTimeStep(ts, &dt);
  for (Vec *w : {&Udot, &V, &D, &Jv}) VecDuplicate(U, w);
  PetscRandom rnd;
  PetscRandomCreate(PETSC_COMM_WORLD, &rnd);
  PetscRandomSetSeed(rnd, 12345);
  PetscRandomSeed(rnd);
  VecSetRandom(V, rnd);
  VecSetRandom(Udot, rnd);
  PetscRandomDestroy(&rnd);
  Mat J;
  TSGetIJacobian(ts, &J, NULL, NULL, NULL);
  Simulation::IJacobian(ts, t, U, Udot, 1.0 / dt, J, J, &sim);
  MatMult(J, V, Jv);
  ResidualDerivative(sim, t, dt, U, Udot, V, D);
  PetscReal nJv, nDiff;
  VecNorm(Jv, NORM_2, &nJv);
  VecAXPY(D, -1.0, Jv);
  VecNorm(D, NORM_2, &nDiff);
  for (Vec *w : {&Udot, &V, &D, &Jv}) VecDestroy(w);
  return nDiff / nJv;
}

double Order(double coarse, double fine, double ratio) {
  return std::log(coarse / fine) / std::log(ratio);
}

std::vector<std::vector<double>> ReadTable(const std::string &path, std::vector<std::string> *names,
                                           int skip) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  for (int i = 0; i <= skip; ++i) std::getline(in, line);
  std::stringstream hs(line);
  names->clear();
  for (std::string s; std::getline(hs, s, ',');) names->push_back(s);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> r;
    std::stringstream ls(line);
    // strtod, not stod: stod throws on a subnormal value (ERANGE), which the output may hold
    for (std::string s; std::getline(ls, s, ',');) {
      char *end = nullptr;
      r.push_back(std::strtod(s.c_str(), &end));
      if (end == s.c_str()) throw std::runtime_error(path + ": not a number: " + s);
    }
    rows.push_back(r);
  }
  return rows;
}

Table LoadTable(const std::string &path, int skip) {
  Table t;
  t.rows = ReadTable(path, &t.names, skip);
  return t;
}

size_t Table::column(const std::string &name) const {
  const size_t col = std::find(names.begin(), names.end(), name) - names.begin();
  if (col == names.size()) throw std::runtime_error("no column " + name);
  return col;
}

double Table::max(const std::string &name) const {
  const size_t col = column(name);
  double m = -1e300;
  for (const auto &r : rows) m = std::max(m, r.at(col));
  return m;
}

double Table::min(const std::string &name) const {
  const size_t col = column(name);
  double m = 1e300;
  for (const auto &r : rows) m = std::min(m, r.at(col));
  return m;
}

double SeriesValue(const std::string &dir, const std::string &column, int row) {
  const Table t = LoadTable(dir + "/series.csv");
  return t.rows.at(row < 0 ? t.rows.size() + row : row).at(t.column(column));
}

} // namespace holdfast::test
