// WASM side of bench/peers/run: the same driver as native_astar.cpp, compiled with em++ together
// with core/src/*.cpp and core/io/src/*.cpp and run under node (-sNODERAWFS=1 reads the files).
#include "astar_queries.hpp"

int main(int argc, char** argv) { return fieldstar_peers::runQueries(argc, argv); }
