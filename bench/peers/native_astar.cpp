// Native side of bench/peers/run: our core A* over Moving AI queries (see astar_queries.hpp).
#include "astar_queries.hpp"

int main(int argc, char** argv) { return fieldstar_peers::runQueries(argc, argv); }
