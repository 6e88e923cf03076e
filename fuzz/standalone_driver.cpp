// A small fuzz driver for compilers without libFuzzer: mutates the seed files
// given on the command line (and pure random bytes) for a bounded time or
// number of runs, and feeds every input to LLVMFuzzerTestOneInput.
//
//   fuzz_scenario_loader [--seconds S] [--runs N] [--seed K] SEED_FILE...

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include "terraclean/scenario/rng.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

using terraclean::scenario::Rng;

/// Fragments that stress a JSON reader and the scenario rules.
constexpr std::string_view kFragments[] = {
    "{",       "}",        "[",      "]",        ",",         ":",       "\"",        "null",   "true",
    "-1",      "0",        "1e999",  "-1e999",   "1e-320",    "NaN",     "Infinity",  "\\u0000", "\\ud800",
    "\xff",    "\xc3",     "[[[[",   "{\"a\":",  "\"box\"",   "\"circle\"", "\"polygon\"", "\"id\"",
    "9223372036854775808", "-0",    "0.5",      "[0,0]",     "[[0,0],[1,0],[1,1]]", "\"shape\":\"box\"",
};

std::size_t pick(Rng& rng, std::size_t bound) { return bound == 0 ? 0 : static_cast<std::size_t>(rng.below(bound)); }

void mutate(std::string& text, Rng& rng, const std::vector<std::string>& corpus) {
  const std::size_t steps = 1 + pick(rng, 8);
  for (std::size_t step = 0; step < steps; ++step) {
    const std::size_t at = pick(rng, text.size() + 1);
    switch (pick(rng, 7)) {
      case 0:  // flip a byte
        if (!text.empty()) {
          text[pick(rng, text.size())] = static_cast<char>(rng.below(256));
        }
        break;
      case 1:  // insert a fragment
        text.insert(at, kFragments[pick(rng, std::size(kFragments))]);
        break;
      case 2:  // delete a range
        text.erase(at, pick(rng, 16));
        break;
      case 3:  // duplicate a range
        text.insert(at, text.substr(pick(rng, text.size() + 1), pick(rng, 32)));
        break;
      case 4:  // replace a digit run with a fragment
        if (const std::size_t digit = text.find_first_of("0123456789", at); digit != std::string::npos) {
          const std::size_t end = text.find_first_not_of("0123456789.e-", digit);
          text.replace(digit, (end == std::string::npos ? text.size() : end) - digit,
                       kFragments[pick(rng, std::size(kFragments))]);
        }
        break;
      case 5:  // splice in part of another seed
        if (!corpus.empty()) {
          const std::string& other = corpus[pick(rng, corpus.size())];
          text.insert(at, other.substr(pick(rng, other.size() + 1), pick(rng, 200)));
        }
        break;
      default:  // truncate
        text.resize(at);
        break;
    }
  }
}

std::string random_bytes(Rng& rng) {
  std::string text(pick(rng, 256), '\0');
  for (char& c : text) {
    c = static_cast<char>(rng.below(256));
  }
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 10.0;
  long long runs = -1;
  std::uint64_t seed = 1;
  std::vector<std::string> corpus;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if ((arg == "--seconds" || arg == "--runs" || arg == "--seed") && i + 1 < argc) {
      const char* value = argv[++i];
      if (arg == "--seconds") {
        seconds = std::strtod(value, nullptr);
      } else if (arg == "--runs") {
        runs = std::strtoll(value, nullptr, 10);
      } else {
        seed = std::strtoull(value, nullptr, 10);
      }
      continue;
    }
    std::ifstream in(arg, std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "cannot read seed file %s\n", arg.c_str());
      return 2;
    }
    corpus.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }

  Rng rng(seed);
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  long long executed = 0;
  for (const std::string& input : corpus) {  // every seed as it is, first
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
    ++executed;
  }
  while ((runs < 0 || executed < runs) && elapsed() < seconds) {
    std::string input;
    if (corpus.empty() || rng.below(10) == 0) {
      input = random_bytes(rng);
    } else {
      input = corpus[pick(rng, corpus.size())];
      mutate(input, rng, corpus);
    }
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
    ++executed;
  }
  std::printf("fuzz: %lld inputs in %.1f s, no crash\n", executed, elapsed());
  return 0;
}
