#pragma once
// Test support: run a scene given as an options string, on any communicator.
#include "holdfast/Simulation.hpp"
#include <stdexcept>
#include <memory>
#include <string>
#include <vector>

namespace holdfast::test {

// Replaces the options database with `options` and sets the scene up (and runs it when `run`).
std::unique_ptr<Simulation> Scene(const std::string &options, bool run = true,
                                  MPI_Comm comm = PETSC_COMM_WORLD);

// Offset of a named field's first component within a cell's block of unknowns (throws when the scene
// has no such field), so that tests read fields by name: u[ownedIndex(c) + FieldOffset(sim, "pressure")].
int FieldOffset(const Simulation &sim, const std::string &field);

// |J v - (F(U + eps v) - F(U - eps v)) / (2 eps)| / |J v| for a random direction v (and Udot + shift eps v),
// at the scene's current state, time and step: how far the AD Jacobian is from the residual's derivative.
double JacobianError(Simulation &sim);
// (F(U + eps v, Udot + eps v / dt) - F(U - eps v, Udot - eps v / dt)) / (2 eps) into D: the residual's
// derivative along v, with the rate of implicit Euler's step dt.
void ResidualDerivative(Simulation &sim, double t, double dt, Vec U, Vec Udot, Vec v, Vec D);

// Observed order of convergence from errors on meshes refined by `ratio`.
double Order(double coarse, double fine, double ratio = 2.0);

// A numeric CSV file: its header names and rows, after `skip` leading lines (a comment line).
std::vector<std::vector<double>> ReadTable(const std::string &path, std::vector<std::string> *names,
                                           int skip = 0);

// A numeric CSV file with its column names; column() throws on a name it lacks.
struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  size_t column(const std::string &name) const;
  double max(const std::string &name) const; // over all rows
  double min(const std::string &name) const;
};
Table LoadTable(const std::string &path, int skip = 0);

// Last row of a series.csv column, read on every rank.
double SeriesValue(const std::string &dir, const std::string &column, int row = -1);

} // namespace holdfast::test
