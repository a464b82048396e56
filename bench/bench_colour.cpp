// The MP4 sink's colour conversion, 1280x720 BGRA to BT.709 limited-range yuv420p: its integer
// loop (renderer/yuv420.cpp; SSE2, and the portable loops) against libswscale configured as the sink had it before (bicubic,
// accurate rounding, bit-exact), on the same frame in the same run.
//
//   cmake --build build --target benchmarks && build/bench/bench_colour
#include <benchmark/benchmark.h>

extern "C" {
#include <libswscale/swscale.h>
}

#include <vector>

#include "tptdg/render/test_pattern.hpp"
#include "yuv420.hpp"

namespace {

namespace render = tptdg::render;
constexpr int k_width = 1280, k_height = 720;

render::Image pattern() {
  render::Image frame(k_width, k_height);
  render::draw_test_pattern(frame, 7, 300);
  return frame;
}

struct Planes {
  std::vector<std::uint8_t> y = std::vector<std::uint8_t>(k_width * k_height);
  std::vector<std::uint8_t> cb = std::vector<std::uint8_t>(k_width * k_height / 4);
  std::vector<std::uint8_t> cr = std::vector<std::uint8_t>(k_width * k_height / 4);
};

template <auto convert>
void colour_loop(benchmark::State& state) {
  const render::Image frame = pattern();
  Planes p;
  for (auto _ : state) {
    convert(frame.pixels.data(), k_width, k_height,
            {p.y.data(), k_width, p.cb.data(), k_width / 2, p.cr.data(), k_width / 2});
    benchmark::DoNotOptimize(p.y.data());
  }
}

// The sink's conversion (SSE2 on x86-64), and the same bytes by the portable loops alone.
void colour_bt709_integer(benchmark::State& state) { colour_loop<render::detail::bt709_yuv420>(state); }
BENCHMARK(colour_bt709_integer)->Unit(benchmark::kMillisecond);
void colour_bt709_portable(benchmark::State& state) { colour_loop<render::detail::bt709_yuv420_portable>(state); }
BENCHMARK(colour_bt709_portable)->Unit(benchmark::kMillisecond);

void colour_swscale(benchmark::State& state) {
  const render::Image frame = pattern();
  Planes p;
  SwsContext* sws = sws_getContext(k_width, k_height, AV_PIX_FMT_RGB32, k_width, k_height, AV_PIX_FMT_YUV420P,
                                   SWS_BICUBIC | SWS_ACCURATE_RND | SWS_BITEXACT, nullptr, nullptr, nullptr);
  sws_setColorspaceDetails(sws, sws_getCoefficients(SWS_CS_ITU709), 1, sws_getCoefficients(SWS_CS_ITU709), 0, 0,
                           1 << 16, 1 << 16);
  const std::uint8_t* src[1] = {reinterpret_cast<const std::uint8_t*>(frame.pixels.data())};
  const int src_stride[1] = {k_width * 4};
  std::uint8_t* dst[3] = {p.y.data(), p.cb.data(), p.cr.data()};
  const int dst_stride[3] = {k_width, k_width / 2, k_width / 2};
  for (auto _ : state) {
    sws_scale(sws, src, src_stride, 0, k_height, dst, dst_stride);
    benchmark::DoNotOptimize(p.y.data());
  }
  sws_freeContext(sws);
}
BENCHMARK(colour_swscale)->Unit(benchmark::kMillisecond);

}  // namespace
