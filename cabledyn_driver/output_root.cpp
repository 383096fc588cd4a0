#include "output_root.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace cabledyn::driver {
namespace {

namespace fs = std::filesystem;

bool same_file(const std::string& a, const std::string& b) {
  std::error_code error;
  if (fs::exists(a, error) && fs::exists(b, error)) return fs::equivalent(a, b, error);
  return fs::weakly_canonical(a, error) == fs::weakly_canonical(b, error);
}

}  // namespace

std::vector<std::string> result_files(const std::string& out_root, const std::vector<int>& line_ids) {
  std::vector<std::string> files{out_root + ".out", out_root + ".static.out", out_root + ".elements.out",
                                 out_root + ".write_check.tmp", out_root + ".cabledyn.lock",
                                 out_root + ".failures.json"};
  for (int id : line_ids) {
    const std::string stem = out_root + ".Line" + std::to_string(id);
    files.push_back(stem + ".p.out");
    files.push_back(stem + ".t.out");
    files.push_back(stem + ".range.out");
  }
  return files;
}

std::optional<std::string> overwrite_conflict(const std::string& out_root, const std::string& deck,
                                              const std::vector<std::string>& inputs,
                                              const std::vector<int>& line_ids) {
  for (const std::string& file : result_files(out_root, line_ids)) {
    if (same_file(file, deck))
      return "CableDyn_driver: output root \"" + out_root + "\" would overwrite the input deck";
    for (const std::string& input : inputs)
      if (same_file(file, input))
        return "CableDyn_driver: output root \"" + out_root + "\" would overwrite the input file \"" + input +
               "\" that the deck reads";
  }
  return std::nullopt;
}

std::optional<std::string> probe_writable(const std::string& out_root) {
  const std::string probe = out_root + ".write_check.tmp";
  {
    std::ofstream stream(probe, std::ios::trunc);
    if (stream && (stream << "probe\n")) {
      stream.close();
      std::remove(probe.c_str());
      return std::nullopt;
    }
  }
  return "CableDyn_driver: cannot write output files at \"" + out_root +
         "\" (check that the directory exists and is writable)";
}

std::optional<RunLock> RunLock::acquire(const std::string& out_root, std::string& error) {
  const std::string path = out_root + ".cabledyn.lock";
  const int descriptor = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (descriptor < 0) {
    error = "CableDyn_driver: cannot write output files at \"" + out_root + "\": " + std::strerror(errno);
    return std::nullopt;
  }
  if (::flock(descriptor, LOCK_EX | LOCK_NB) != 0) {
    ::close(descriptor);
    error = "CableDyn_driver: another CableDyn run is writing output root \"" + out_root +
            "\" (wait for it to finish or choose another output root)";
    return std::nullopt;
  }
  return RunLock(descriptor, path);
}

RunLock::RunLock(RunLock&& other) noexcept
    : descriptor_(other.descriptor_), path_(std::move(other.path_)) {
  other.descriptor_ = -1;
}

RunLock::~RunLock() {
  if (descriptor_ < 0) return;
  ::unlink(path_.c_str());
  ::flock(descriptor_, LOCK_UN);
  ::close(descriptor_);
}

}  // namespace cabledyn::driver
