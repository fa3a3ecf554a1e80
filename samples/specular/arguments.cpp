#include "samples/specular/arguments.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

namespace spec::cli {
namespace {

bool contains(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

[[noreturn]] void bad(const std::string& name, const std::string& value, const std::string& why) {
  throw UsageError(name + " " + value + ": " + why);
}

// Parses the whole of `text` as a finite float, or returns nothing.
std::optional<float> parseFloat(const std::string& text) {
  float value = 0.0f;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<int64_t> parseInteger(const std::string& text) {
  int64_t value = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

}  // namespace

Arguments::Arguments(const std::vector<std::string>& args, const std::vector<std::string>& valueOptions,
                     const std::vector<std::string>& flags) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.rfind("--", 0) != 0 || arg == "--") {
      positional_.push_back(arg);
      continue;
    }
    if (contains(flags, arg)) {
      flags_.push_back(arg);
    } else if (contains(valueOptions, arg)) {
      if (i + 1 >= args.size()) throw UsageError(arg + ": missing value");
      if (values_.count(arg)) throw UsageError(arg + ": given twice");
      values_[arg] = args[++i];
    } else {
      throw UsageError(arg + ": unknown option (see --help)");
    }
  }
}

bool Arguments::has(const std::string& name) const {
  return contains(flags_, name) || values_.count(name) > 0;
}

std::optional<std::string> Arguments::text(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::optional<int64_t> Arguments::integer(const std::string& name, int64_t min, int64_t max) const {
  auto value = text(name);
  if (!value) return std::nullopt;
  auto parsed = parseInteger(*value);
  if (!parsed) bad(name, *value, "expected an integer");
  if (*parsed < min || *parsed > max)
    bad(name, *value, "expected an integer from " + std::to_string(min) + " to " + std::to_string(max));
  return parsed;
}

std::optional<float> Arguments::number(const std::string& name, float min, float max) const {
  auto value = text(name);
  if (!value) return std::nullopt;
  auto parsed = parseFloat(*value);
  if (!parsed) bad(name, *value, "expected a finite number");
  if (*parsed < min || *parsed > max) {
    std::ostringstream range;
    range << "expected a number from " << min << " to " << max;
    bad(name, *value, range.str());
  }
  return parsed;
}

std::optional<glm::vec3> Arguments::vec3(const std::string& name) const {
  auto value = text(name);
  if (!value) return std::nullopt;
  // Exactly three comma-separated numbers: an empty component ("1,2,3,",
  // "1,,3") is an error, not skipped.
  glm::vec3 result(0.0f);
  size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const size_t comma = value->find(',', start);
    const bool last = i == 2;
    if (last != (comma == std::string::npos)) bad(name, *value, "expected three finite numbers X,Y,Z");
    auto parsed = parseFloat(value->substr(start, last ? std::string::npos : comma - start));
    if (!parsed) bad(name, *value, "expected three finite numbers X,Y,Z");
    result[i] = *parsed;
    start = comma + 1;
  }
  return result;
}

std::optional<glm::uvec2> Arguments::size(const std::string& name, uint32_t maxSide) const {
  auto value = text(name);
  if (!value) return std::nullopt;
  const size_t x = value->find('x');
  if (x == std::string::npos) bad(name, *value, "expected WxH, for example 512x512");
  auto w = parseInteger(value->substr(0, x));
  auto h = parseInteger(value->substr(x + 1));
  if (!w || !h) bad(name, *value, "expected WxH, for example 512x512");
  if (*w < 1 || *h < 1 || *w > maxSide || *h > maxSide)
    bad(name, *value, "width and height must be from 1 to " + std::to_string(maxSide));
  return glm::uvec2(uint32_t(*w), uint32_t(*h));
}

std::optional<std::string> Arguments::choice(const std::string& name,
                                             const std::vector<std::string>& choices) const {
  auto value = text(name);
  if (!value) return std::nullopt;
  if (!contains(choices, *value)) {
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : "|") + c;
    bad(name, *value, "expected one of " + list);
  }
  return value;
}

}  // namespace spec::cli
