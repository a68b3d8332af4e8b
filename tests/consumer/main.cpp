// Parses the goal file named on the command line with the installed library; prints it back.
#include <iostream>
#include <selfsim/selfsim.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: consumer FILE.goals\n";
    return 2;
  }
  try {
    std::cout << selfsim::canonical(selfsim::load_goal_file(argv[1]));
  } catch (const selfsim::InputError& error) {
    std::cerr << error.what() << "\n";
    return 2;
  }
  return 0;
}
