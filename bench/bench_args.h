// The benchmarks' command lines: one walk over argv for the hand-run benchmarks
// (bench_big_volume, bench_dvr, bench_reslice, bench_workstation), so "--size 256" style
// options, their missing values and unknown arguments are handled the same way in each.
#pragma once
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace bench {

// while (args.next()) { if (args.is("--smoke")) ...; else if (args.is("--size")) n = std::stoi(args.value());
// else args.unknown(); }  Errors are std::runtime_error with the text the main prints.
class Args {
 public:
  Args(int argc, char** argv) : argc_(argc), argv_(argv) {}

  bool next() { return ++i_ < argc_; }
  bool is(const char* option) const { return current() == option; }
  // The current option's value, the argument after it.
  std::string value() {
    if (i_ + 1 >= argc_) throw std::runtime_error(current() + " needs a value");
    return argv_[++i_];
  }
  [[noreturn]] void unknown() const { throw std::runtime_error("unknown argument '" + current() + "'"); }

 private:
  std::string current() const { return argv_[i_]; }

  int argc_;
  char** argv_;
  int i_ = 0;  // argv[0] is the program
};

// "2,1,0.5" -> {2, 1, 0.5}; std::invalid_argument for an item that is not a number.
inline std::vector<double> numberList(const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) out.push_back(std::stod(item));
  return out;
}

}  // namespace bench
