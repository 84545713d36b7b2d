// `ddslam security ...` (see security_verb.hpp).
#include "security_verb.hpp"

#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_args.hpp"
#include "keystore.hpp"
#include "runtime/component.hpp"
#include "verb_table.hpp"

namespace ddslam::cli {
namespace {

std::vector<std::string> Topics(const std::string& list) {
  std::vector<std::string> topics;
  std::istringstream parts(list);
  for (std::string t; std::getline(parts, t, ',');) {
    if (!t.empty()) topics.push_back(t);
  }
  return topics;
}

}  // namespace

// Dispatch (verb_table.cpp) has answered --help and checked that argv[1] is a verb of the table.
int SecurityMain(int argc, char** argv) {
  const std::string verb = argv[1];
  CliArgs args(argc - 1, argv + 1);
  try {
    if (verb == "create-keystore") {
      const auto positional = args.Positional();
      if (positional.size() != 1) throw std::invalid_argument("expected DIR");
      CreateKeystore(positional[0]);
      std::cout << positional[0] << ": keystore ready (CA in public/ and private/, enclaves/governance.p7s)\n";
      return kExitOk;
    }
    if (verb == "create-enclave") {
      EnclavePermissions permissions;
      if (auto p = args.Value("--publish")) permissions.publish = Topics(*p);
      if (auto s = args.Value("--subscribe")) permissions.subscribe = Topics(*s);
      permissions.validity_days = static_cast<int>(args.Integer("--days", 3650, 1, 36500));
      const auto positional = args.Positional();
      if (positional.size() != 2) throw std::invalid_argument("expected DIR NAME");
      CreateEnclave(positional[0], positional[1], permissions);
      std::cout << positional[0] << "/enclaves" << positional[1] << ": enclave ready\n";
      return kExitOk;
    }
    std::cerr << "ddslam security: unknown verb '" << verb << "'\n";
    PrintGroupUsage(*FindVerb("security"));
    return kExitConfig;
  } catch (const KeystoreError& e) {
    std::cerr << "ddslam security " << verb << ": " << e.what() << "\n";
    return kExitFailure;
  } catch (const std::invalid_argument& e) {
    std::cerr << "ddslam security " << verb << ": " << e.what() << " (see ddslam security --help)\n";
    return kExitConfig;
  }
}

}  // namespace ddslam::cli
