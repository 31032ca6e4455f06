#include "seiche/exec/work_profile.hpp"

namespace seiche::exec {

const char* work_name(Work work) {
  switch (work) {
    case Work::PairPass: return "pair passes";
    case Work::Pointwise: return "pointwise stages";
    case Work::Reduction: return "reductions";
    case Work::NeighbourBuild: return "neighbour builds";
    case Work::NeighbourRefinement: return "neighbour refinements";
    case Work::GhostUpdate: return "ghost updates";
    case Work::Sorting: return "particle sorting";
  }
  return "work";
}

}  // namespace seiche::exec
