// Ceres writes through glog, which without initialisation prints "Logging before
// InitGoogleLogging()" and each solver remark to stderr. The run reports what the fit met (the
// covariance, the bounds, the guards) in report.json, so only glog's fatal lines are let through.
#include <glog/logging.h>

#include "commands.hpp"

namespace skydome::cli {

void QuietCeresLogging(const char* program) {
  FLAGS_minloglevel = google::GLOG_FATAL;
  FLAGS_logtostderr = true;
  google::InitGoogleLogging(program);
}

}  // namespace skydome::cli
