// Shared by the benchmarks: their options `--name value`. Anything else (an unknown
// option, a missing value, a value that is not a number where one is needed) prints
// the usage and exits with 2: no option is ignored.
#ifndef QUADPART_BENCHMARK_BENCH_ARGUMENTS_H
#define QUADPART_BENCHMARK_BENCH_ARGUMENTS_H

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

class Bench_arguments {
public:
  //! \param names the accepted options, e.g. {"--repeat", "--data"}
  //! \param positional what bare arguments mean (nullptr: none are accepted)
  Bench_arguments(int argc, char** argv, std::initializer_list<const char*> names, const char* positional = nullptr)
      : program_(argv[0]), names_(names), positional_name_(positional) {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a.rfind("--", 0) != 0) {
        if (!positional_name_) fail("unexpected argument '" + a + "'");
        positional_.push_back(a);
        continue;
      }
      bool known = false;
      for (const char* n : names_) known = known || a == n;
      if (!known) fail("unknown option '" + a + "'");
      if (i + 1 >= argc) fail("option '" + a + "' needs a value");
      values_.emplace_back(a, argv[++i]);
    }
  }
  //! The last value of `name`, or `fallback`.
  std::string text(const char* name, const std::string& fallback) const {
    std::string v = fallback;
    for (const auto& nv : values_)
      if (nv.first == name) v = nv.second;
    return v;
  }
  //! Every value of `name`, as numbers.
  std::vector<double> reals(const char* name) const {
    std::vector<double> out;
    for (const auto& nv : values_)
      if (nv.first == name) out.push_back(number(nv));
    return out;
  }
  double real(const char* name, double fallback) const {
    const std::vector<double> v = reals(name);
    return v.empty() ? fallback : v.back();
  }
  //! An integer at least `min`.
  long integer(const char* name, long fallback, long min) const {
    const double x = real(name, static_cast<double>(fallback));
    if (x != static_cast<double>(static_cast<long>(x)) || x < static_cast<double>(min))
      fail(std::string("option '") + name + "' needs an integer of at least " + std::to_string(min));
    return static_cast<long>(x);
  }
  const std::vector<std::string>& positional() const { return positional_; }

private:
  double number(const std::pair<std::string, std::string>& nv) const {
    char* end = nullptr;
    errno = 0;
    const double x = std::strtod(nv.second.c_str(), &end);
    if (nv.second.empty() || *end != '\0' || errno == ERANGE)
      fail("option '" + nv.first + "' needs a number, got '" + nv.second + "'");
    return x;
  }
  [[noreturn]] void fail(const std::string& why) const {
    std::string usage = program_;
    for (const char* n : names_) usage += std::string(" [") + n + " VALUE]";
    if (positional_name_) usage += std::string(" [") + positional_name_ + "...]";
    std::fprintf(stderr, "%s: %s\nusage: %s\n", program_.c_str(), why.c_str(), usage.c_str());
    std::exit(2);
  }
  std::string program_;
  std::vector<const char*> names_;
  const char* positional_name_;
  std::vector<std::pair<std::string, std::string>> values_;
  std::vector<std::string> positional_;
};

#endif
