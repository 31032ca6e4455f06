// The `seiche` executable: first the OpenMP wait policy (wait_policy.hpp: this may re-execute
// the binary), then every argument goes to seiche::app::seiche_main (commands.hpp).
#include <string>
#include <vector>

#include "seiche/app/commands.hpp"
#include "seiche/app/wait_policy.hpp"

int main(int argc, char** argv) {
  seiche::app::choose_wait_policy(argv);
  return seiche::app::seiche_main(std::vector<std::string>(argv + 1, argv + argc));
}
