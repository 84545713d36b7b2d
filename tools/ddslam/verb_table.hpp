#pragma once
// The ddslam command line's verbs and sub-verbs, declared once: `ddslam --help`, each group's
// `--help`, each sub-verb's `--help` and the test that walks them all come from this table.
#include <string>
#include <vector>

namespace ddslam::cli {

// One sub-verb of a verb group (`eval ate`): its arguments and what it does.
struct SubVerb {
  std::string name;
  std::string arguments;    // after `ddslam GROUP NAME`
  std::string description;  // the usage's body; may be empty
  // True when it parses --help itself (it runs as a component and also lists --config / --set).
  bool prints_own_help = false;
};

// One verb: a single one (`run`) or a group of sub-verbs (`eval`).
struct Verb {
  std::string name;
  std::string summary_arguments;                 // the argument part of its `ddslam --help` line
  std::string summary;                           // ... and what it does
  std::vector<SubVerb> sub_verbs;                // empty: a single verb
  int (*main)(int argc, char** argv) = nullptr;  // argv[0] is the verb
  std::string footer;                            // after the group's sub-verb list
};

const std::vector<Verb>& Verbs();

// The verb or sub-verb named, or nullptr.
const Verb* FindVerb(const std::string& name);
const SubVerb* FindSubVerb(const Verb& verb, const std::string& name);

// `ddslam --help`.
void PrintUsage();
// `ddslam GROUP --help`: every sub-verb with its arguments and description.
void PrintGroupUsage(const Verb& verb);
// `ddslam GROUP SUB --help`.
void PrintSubVerbUsage(const Verb& verb, const SubVerb& sub_verb);
// "usage: ddslam GROUP SUB ARGUMENTS", for the error of a sub-verb given the wrong arguments.
std::string UsageLine(const std::string& group, const std::string& sub_verb);

// Runs the command line: the verb table's dispatch, with --help answered for every verb and
// sub-verb (exit 0). `ddslam --verbs` lists "VERB" or "VERB SUB" a line, for the tests.
int Dispatch(int argc, char** argv);

}  // namespace ddslam::cli
