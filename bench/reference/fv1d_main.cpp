// fv1d: prints the L1 depth error table of docs/numerics.md for the 1 | 0.5 m dam break (x0 = 1 on
// [0, 2] m, t = 0.1 s) from the finite-volume reference, or writes one run's cells as CSV.
//   fv1d                       the table for N = 100, 200, 400, 800
//   fv1d --cells N --scheme first|muscl [--hl 1 --hr 0.5 --t-end 0.1] --csv FILE
#include <cstdio>
#include <cstring>
#include <string>

#include "reference/fv1d.hpp"
#include "support/error_metrics.hpp"
#include "support/exact_solutions.hpp"

namespace {

using seiche::reference::Fv1dScheme;

double l1_against_stoker(const seiche::reference::Fv1dResult& run,
                         const seiche::test_support::StokerSolution& stoker, double t) {
  const auto kinks = stoker.kinks(t);
  return seiche::test_support::l1_error_cell_averages(
      run.edges, run.depth, [&](double x) { return stoker.depth(x, t); }, kinks);
}

}  // namespace

int main(int argc, char** argv) {
  int cells = 0;
  double hl = 1.0, hr = 0.5, x0 = 1.0, length = 2.0, t_end = 0.1, cfl = 0.9;
  std::string scheme = "muscl", csv;
  for (int k = 1; k + 1 < argc; k += 2) {
    const std::string name = argv[k];
    const char* value = argv[k + 1];
    if (name == "--cells")
      cells = std::stoi(value);
    else if (name == "--scheme")
      scheme = value;
    else if (name == "--hl")
      hl = std::stod(value);
    else if (name == "--hr")
      hr = std::stod(value);
    else if (name == "--x0")
      x0 = std::stod(value);
    else if (name == "--length")
      length = std::stod(value);
    else if (name == "--t-end")
      t_end = std::stod(value);
    else if (name == "--cfl")
      cfl = std::stod(value);
    else if (name == "--csv")
      csv = value;
    else {
      std::fprintf(stderr, "fv1d: unknown option %s\n", name.c_str());
      return 2;
    }
  }
  if (argc % 2 == 0) {
    std::fprintf(stderr, "fv1d: every option takes a value\n");
    return 2;
  }
  const seiche::test_support::StokerSolution stoker({hl, hr, x0, 9.81});
  const auto initial = [&](double x) { return x < x0 ? hl : hr; };
  if (cells == 0) {
    std::printf("| N | FV first order (HLL) | FV MUSCL-Hancock (van Leer) |\n|---|---|---|\n");
    for (int n : {100, 200, 400, 800}) {
      double errors[2];
      int column = 0;
      for (auto kind : {Fv1dScheme::FirstOrder, Fv1dScheme::MusclHancock}) {
        const auto run =
            seiche::reference::solve_shallow_water_1d({n, length, cfl, 9.81, kind}, initial, t_end);
        errors[column++] = l1_against_stoker(run, stoker, t_end);
      }
      std::printf("| %d | %.3g | %.3g |\n", n, errors[0], errors[1]);
    }
    return 0;
  }
  const auto kind = scheme == "first" ? Fv1dScheme::FirstOrder : Fv1dScheme::MusclHancock;
  const auto run =
      seiche::reference::solve_shallow_water_1d({cells, length, cfl, 9.81, kind}, initial, t_end);
  std::printf("steps %d, L1 depth error %.6g\n", run.steps, l1_against_stoker(run, stoker, t_end));
  if (!csv.empty()) {
    FILE* file = std::fopen(csv.c_str(), "w");
    if (!file) {
      std::fprintf(stderr, "fv1d: cannot write %s\n", csv.c_str());
      return 1;
    }
    std::fprintf(file, "x,b,v\n");
    for (int i = 0; i < cells; ++i)
      std::fprintf(file, "%.10g,%.10g,%.10g\n", 0.5 * (run.edges[i] + run.edges[i + 1]),
                   run.depth[i], run.velocity[i]);
    std::fclose(file);
  }
  return 0;
}
