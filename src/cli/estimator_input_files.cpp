#include "estimator_input_files.hpp"

#include <sys/stat.h>

#include "sideslip/external/external_estimator.hpp"

namespace sideslip::cli {

std::vector<std::string> estimator_input_files(const EstimatorSettings& settings) {
  std::vector<std::string> files;
  for (const auto& [id, external] : settings.external) {
    const std::vector<std::string> argv = external_command_argv(external);
    for (std::size_t i = 0; i < argv.size(); ++i) {
      const std::string& argument = argv[i];
      if (i == 0 && argument.find('/') == std::string::npos) continue;
      struct stat st {};
      if (::stat(argument.c_str(), &st) == 0 && S_ISREG(st.st_mode)) files.push_back(argument);
    }
  }
  return files;
}

}  // namespace sideslip::cli
