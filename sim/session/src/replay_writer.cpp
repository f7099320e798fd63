// JSON-lines replay output; see the header.
#include "sim/replay_writer.hpp"

#include <stdexcept>

namespace sim {

namespace {

void write_pose(std::FILE* file, const std::array<double, 16>& values) {
  std::fputc('[', file);
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::fprintf(file, i == 0 ? "%.6g" : ",%.6g", values[i]);
  }
  std::fputc(']', file);
}

}  // namespace

ReplayWriter::ReplayWriter(const std::string& path) {
  if (path.empty()) {
    return;
  }
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) {
    throw std::runtime_error(path + ": cannot write the replay file");
  }
}

ReplayWriter::~ReplayWriter() {
  if (file_ != nullptr) {
    std::fclose(file_);
  }
}

void ReplayWriter::write(double time_s, const planner::Pose& X_ObjectHand,
                         std::span<const double> dofs_rad,
                         const firmware::ControlTelemetry& telemetry,
                         firmware::LifecycleState lifecycle,
                         const planner::online::GraspSolution* followed) {
  if (file_ == nullptr) {
    return;
  }
  std::fprintf(file_, "{\"t\":%.3f,\"X_ObjectHand\":", time_s);
  write_pose(file_, planner::to_row_major(X_ObjectHand));
  std::fputs(",\"joints_rad\":[", file_);
  for (std::size_t i = 0; i < dofs_rad.size(); ++i) {
    std::fprintf(file_, i == 0 ? "%.5f" : ",%.5f", dofs_rad[i]);
  }
  std::fprintf(file_, "],\"state\":\"%s\",\"lifecycle\":\"%s\",\"solutions\":%u,\"best\":",
               std::string(firmware::to_string(telemetry.interaction)).c_str(),
               std::string(firmware::to_string(lifecycle)).c_str(), telemetry.solution_count);
  if (followed == nullptr) {
    std::fputs("null", file_);
  } else {
    std::fprintf(file_, "{\"id\":%llu,\"epsilon\":%.6g,\"X_ObjectHand\":",
                 static_cast<unsigned long long>(followed->solution_id), followed->epsilon);
    write_pose(file_, followed->X_ObjectHand);
    std::fputc('}', file_);
  }
  std::fputs("}\n", file_);
}

}  // namespace sim
