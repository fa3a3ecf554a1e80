#pragma once
// Order statistics of repeated measurements: every figure the benchmark
// reports is the median of its runs, so one run disturbed by other work on a
// shared machine moves it little.
#include <vector>

namespace spec::bench {

// The middle value (the upper middle for an even count); 0 for none.
double median(std::vector<double> values);
// The value below which a share `q` (0..1) of the values lie (nearest rank); 0 for none.
double percentile(std::vector<double> values, double q);
double mean(const std::vector<double>& values);

}  // namespace spec::bench
