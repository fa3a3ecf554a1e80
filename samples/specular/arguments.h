#pragma once
// Command-line parsing for the `specular` tool: options of the form
// `--name value` or `--flag`, each parsed and range-checked with a one-line
// error that names the option and the bad value.
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace spec::cli {

// A usage error: unknown option, missing or nonsense value. Exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Arguments {
 public:
  // `valueOptions` take a value, `flags` do not; anything else is an unknown option.
  Arguments(const std::vector<std::string>& args, const std::vector<std::string>& valueOptions,
            const std::vector<std::string>& flags);

  bool has(const std::string& name) const;
  std::optional<std::string> text(const std::string& name) const;
  std::vector<std::string> positional() const { return positional_; }

  // Typed getters; each throws UsageError naming the option and value.
  std::optional<int64_t> integer(const std::string& name, int64_t min, int64_t max) const;
  std::optional<float> number(const std::string& name, float min, float max) const;
  std::optional<glm::vec3> vec3(const std::string& name) const;
  // "WxH" with 1 <= W, H <= maxSide.
  std::optional<glm::uvec2> size(const std::string& name, uint32_t maxSide) const;
  // One of `choices`.
  std::optional<std::string> choice(const std::string& name, const std::vector<std::string>& choices) const;

 private:
  std::map<std::string, std::string> values_;
  std::vector<std::string> flags_;
  std::vector<std::string> positional_;
};

}  // namespace spec::cli
