// ddslam: the command-line entry point; the verbs are in verb_table.cpp, each group in its own file.
#include "verb_table.hpp"

int main(int argc, char** argv) { return ddslam::cli::Dispatch(argc, argv); }
