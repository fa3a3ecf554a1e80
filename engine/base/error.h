#pragma once
// One error type for bad input and failed operations. Its message is a single
// line that names the input and the problem ("scene.gltf: accessor 3 ..."), so
// hosts print it as it is and exit non-zero.
#include <stdexcept>
#include <string>

namespace spec {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws spec::Error("<input>: <problem>").
[[noreturn]] inline void fail(const std::string& input, const std::string& problem) {
  throw Error(input + ": " + problem);
}

}  // namespace spec
