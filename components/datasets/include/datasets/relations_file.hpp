#pragma once
// Where a CARMEN log's Kuemmerle et al. (2009) relations are: the dataset convention `ddslam run`
// and the accuracy scripts follow.
#include <string>

namespace ddslam::datasets {

// LOG.relations or LOG.relations.gz (LOG without its .clf/.log/.gz endings), else the one
// *.relations(.gz) in the log's directory (the full Intel log, intel-full.clf.gz, comes with
// intel.relations). "" if there is none; with several others "" too, and `why` names them.
std::string FindRelations(const std::string& log_path, std::string& why);

}  // namespace ddslam::datasets
