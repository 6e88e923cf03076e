// Sensor noise of the synthetic overhead camera: the CameraNoise presets and
// the per-frame pass that adds Gaussian read noise and salt-and-pepper pixels
// (see camera_renderer.hpp). Every random draw comes from our own generators,
// seeded from (CameraNoise::seed, frame index), so a frame is the same bytes
// on every machine and in every thread.
//
// The Gaussian is the Irwin-Hall sum of four uniform bytes, which has
// standard deviation sqrt(4 (256^2 - 1) / 12) = 147.80 and excess kurtosis
// -0.3: close enough to normal for image noise, and cheap in SIMD. Sixteen
// independent xorshift64 streams feed one 32-byte chunk of the frame at a
// time, so the compiler can vectorise the whole chunk; results do not depend
// on how it does.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "terraclean/vision/camera_renderer.hpp"

namespace terraclean::vision {
namespace {

constexpr std::uint64_t splitmix64(std::uint64_t& state) {
  state += 0x9E3779B97F4A7C15ULL;
  std::uint64_t z = state;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// The generator state of one frame: a hash of the seed and the frame index.
std::uint64_t frame_stream(std::uint64_t seed, std::uint64_t frame_index, std::uint64_t purpose) {
  std::uint64_t state = seed;
  const std::uint64_t a = splitmix64(state);
  state = frame_index ^ (purpose * 0xD1B54A32D192ED03ULL);
  return a ^ splitmix64(state);
}

constexpr int kLanes = 16;                  // xorshift64 streams
constexpr int kChunk = 32;                  // bytes of the frame per step: 4 random bytes per sample
constexpr int kIrwinHallMean = 2 * 255;     // of the sum of four uniform bytes
constexpr double kIrwinHallStd = 147.80054127; // sqrt(4 * (256^2 - 1) / 12)
constexpr std::uint64_t kLowBytes = 0x00FF00FF00FF00FFULL;

/// Sums of four random bytes, one per frame byte of a chunk, in [0, 1020].
/// Sample k is the 16-bit field k % 4 of pair-sum word k / 4 (defined by
/// shifts, so the stream is the same on every byte order).
inline void irwin_hall_chunk(std::uint64_t* state, std::uint16_t* sums) {
  std::uint64_t word[kLanes];
  for (int j = 0; j < kLanes; ++j) {
    std::uint64_t x = state[j];
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    state[j] = x;
    word[j] = x;
  }
  std::uint64_t pairs[kLanes / 2];
  for (int j = 0; j < kLanes / 2; ++j) {
    const std::uint64_t a = word[j];
    const std::uint64_t b = word[j + kLanes / 2];
    pairs[j] = (a & kLowBytes) + ((a >> 8) & kLowBytes) + (b & kLowBytes) + ((b >> 8) & kLowBytes);
  }
  if constexpr (std::endian::native == std::endian::little) {
    std::memcpy(sums, pairs, sizeof(pairs));
  } else {
    for (int k = 0; k < kChunk; ++k) {
      sums[k] = static_cast<std::uint16_t>(pairs[k / 4] >> (16 * (k % 4)));
    }
  }
}

/// Gaussian noise in 16-bit fixed point: noise = (sum - 510) * `scale` / 1024
/// [1/64 grey level], rounded to the nearest grey level. `scale` <= 32767,
/// i.e. sigma < 73.9 grey levels. The generator state is copied in and out,
/// since a byte pointer may alias it and the compiler would reload it.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__APPLE__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
void add_gaussian_fixed(std::uint8_t* bytes, std::size_t count, std::uint64_t* state_io, std::int16_t scale) {
  std::uint64_t state[kLanes];
  std::memcpy(state, state_io, sizeof(state));
  alignas(32) std::uint16_t sums[kChunk];
  const std::size_t whole = count - count % kChunk;
  for (std::size_t i = 0; i < whole; i += kChunk) {
    irwin_hall_chunk(state, sums);
    std::uint8_t* p = bytes + i;
    for (int k = 0; k < kChunk; ++k) {
      const auto centred = static_cast<std::int16_t>((sums[k] - kIrwinHallMean) * 64);
      const auto noise = static_cast<std::int16_t>((static_cast<std::int32_t>(centred) * scale) >> 16);
      const auto step = static_cast<std::int16_t>((noise + 32) >> 6);  // whole grey levels, rounded
      p[k] = static_cast<std::uint8_t>(std::clamp<std::int16_t>(static_cast<std::int16_t>(p[k] + step), 0, 255));
    }
  }
  std::memcpy(state_io, state, sizeof(state));
  if (whole < count) {
    std::uint8_t tail[kChunk] = {};
    std::memcpy(tail, bytes + whole, count - whole);
    add_gaussian_fixed(tail, kChunk, state_io, scale);
    std::memcpy(bytes + whole, tail, count - whole);
  }
}

/// The same noise in 32-bit arithmetic, for any sigma.
void add_gaussian_wide(std::uint8_t* bytes, std::size_t count, std::uint64_t* state, double sigma) {
  alignas(32) std::uint16_t sums[kChunk];
  const auto scale = static_cast<std::int64_t>(std::llround(sigma / kIrwinHallStd * 65536.0));
  for (std::size_t i = 0; i < count; i += kChunk) {
    irwin_hall_chunk(state, sums);
    const std::size_t n = std::min<std::size_t>(kChunk, count - i);
    for (std::size_t k = 0; k < n; ++k) {
      const std::int64_t value =
          ((static_cast<std::int64_t>(bytes[i + k]) << 16) + (sums[k] - kIrwinHallMean) * scale + 32768) >> 16;
      bytes[i + k] = static_cast<std::uint8_t>(std::clamp<std::int64_t>(value, 0, 255));
    }
  }
}

void require(bool ok, const char* field, double value, const char* rule) {
  if (!ok) {
    throw std::invalid_argument(std::string("CameraNoise.") + field + ": " + rule + ", got " + std::to_string(value));
  }
}

}  // namespace

CameraNoise CameraNoise::moderate(std::uint64_t seed) {
  CameraNoise noise;
  noise.seed = seed;
  noise.gaussian = 4.0;
  noise.salt = 0.0005;
  noise.blur = 0.7;
  noise.gradient = 0.15;
  noise.vignetting = 0.2;
  return noise;
}

CameraNoise CameraNoise::scaled(double level, std::uint64_t seed) {
  require(std::isfinite(level) && level >= 0.0, "level", level, "must be finite and >= 0");
  CameraNoise noise = moderate(seed);
  noise.gaussian *= level;
  noise.salt = std::min(1.0, noise.salt * level);
  noise.blur *= level;
  noise.gradient = std::min(0.95, noise.gradient * level);
  noise.vignetting = std::min(0.95, noise.vignetting * level);
  return noise;
}

void CameraNoise::validate() const {
  const CameraNoise& noise = *this;
  require(std::isfinite(noise.gaussian) && noise.gaussian >= 0.0, "gaussian", noise.gaussian, "must be finite and >= 0");
  require(noise.salt >= 0.0 && noise.salt <= 1.0, "salt", noise.salt, "must be in [0, 1]");
  require(std::isfinite(noise.blur) && noise.blur >= 0.0 && noise.blur <= 20.0, "blur", noise.blur,
          "must be in [0, 20] px");
  require(noise.gradient >= 0.0 && noise.gradient < 1.0, "gradient", noise.gradient, "must be in [0, 1)");
  require(noise.vignetting >= 0.0 && noise.vignetting < 1.0, "vignetting", noise.vignetting, "must be in [0, 1)");
}

void add_sensor_noise(cv::Mat& frame, const CameraNoise& noise, std::uint64_t frame_index) {
  if (frame.empty()) {
    return;
  }
  if (frame.depth() != CV_8U) {
    throw std::invalid_argument("add_sensor_noise: frame must be 8-bit, got depth " + std::to_string(frame.depth()));
  }
  noise.validate();
  if (!frame.isContinuous()) {
    frame = frame.clone();
  }
  auto* bytes = frame.ptr<std::uint8_t>();
  const std::size_t pixels = frame.total();
  const auto channels = static_cast<std::size_t>(frame.channels());

  if (noise.gaussian > 0.0) {
    std::uint64_t seeder = frame_stream(noise.seed, frame_index, 1);
    std::uint64_t state[kLanes];
    for (auto& lane : state) {
      lane = splitmix64(seeder) | 1ULL;  // xorshift needs a non-zero state
    }
    const double scale = std::round(noise.gaussian / kIrwinHallStd * 65536.0);
    if (scale <= 32767.0) {
      add_gaussian_fixed(bytes, pixels * channels, state, static_cast<std::int16_t>(scale));
    } else {
      add_gaussian_wide(bytes, pixels * channels, state, noise.gaussian);
    }
  }

  if (noise.salt > 0.0) {
    // salt x pixels of them, rounded up or down at random; each pixel black
    // or white in every channel.
    std::uint64_t rng = frame_stream(noise.seed, frame_index, 2);
    const double expected = noise.salt * static_cast<double>(pixels);
    const double fraction = static_cast<double>(splitmix64(rng) >> 11) * 0x1.0p-53;
    const auto count = static_cast<std::size_t>(std::floor(expected + fraction));
    for (std::size_t n = 0; n < count; ++n) {
      const std::uint64_t r = splitmix64(rng);
      const auto index = static_cast<std::size_t>(((r >> 32) * static_cast<std::uint64_t>(pixels)) >> 32);
      const std::uint8_t value = (r & 1U) != 0 ? 255 : 0;
      std::memset(bytes + index * channels, value, channels);
    }
  }
}

}  // namespace terraclean::vision
