// Frame sinks: the MP4, GIF and PNG-frame outputs decode back to the frames that went in, with the
// right count, size, rate and duration; they are deterministic; bad input is rejected in one line.
#include <doctest/doctest.h>
#include <gif_lib.h>
#include <sys/stat.h>
#include <unistd.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libswscale/swscale.h>
}

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "temp_dir.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/animation.hpp"
#include "tptdg/render/frame_sink.hpp"
#include "tptdg/render/image.hpp"
#include "tptdg/render/test_pattern.hpp"
#include "yuv420.hpp"

namespace fs = std::filesystem;
using namespace tptdg::render;

namespace {

// A fresh directory, removed at the end of the test.
struct SuiteDir : TempDir {
  SuiteDir() : TempDir("frame_sink") {}
};

std::vector<Image> test_frames(int count, int width, int height) {
  std::vector<Image> frames;
  for (int i = 0; i < count; ++i) {
    Image frame(width, height);
    draw_test_pattern(frame, i, count);
    frames.push_back(std::move(frame));
  }
  return frames;
}

AnimationSummary export_frames(const std::string& output, const std::vector<Image>& frames,
                               double fps, double hold_seconds = 0.0,
                               const EncoderOptions& encoder = {}) {
  AnimationSpec spec;
  spec.output = output;
  spec.width = frames.front().width;
  spec.height = frames.front().height;
  spec.fps = fps;
  spec.frame_count = static_cast<int>(frames.size());
  spec.hold_seconds = hold_seconds;
  AnimationOptions options;
  options.quiet = true;
  options.encoder = encoder;
  return export_animation(
      spec, [&](int i, Image& frame) { frame = frames[static_cast<std::size_t>(i)]; }, options);
}

// Mean absolute difference per channel, in 1/255 units, over opaque images of the same size.
double mean_abs_error(const Image& a, const Image& b) {
  REQUIRE(a.width == b.width);
  REQUIRE(a.height == b.height);
  double sum = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    for (int shift : {16, 8, 0}) {
      sum += std::abs(static_cast<int>((a.pixels[i] >> shift) & 0xFF) -
                      static_cast<int>((b.pixels[i] >> shift) & 0xFF));
    }
  }
  return sum / (3.0 * static_cast<double>(a.pixels.size()));
}

std::string run(const std::string& command) {
  std::unique_ptr<FILE, decltype(&pclose)> pipe(popen(command.c_str(), "r"), &pclose);
  REQUIRE(pipe != nullptr);
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, pipe.get())) out.append(buf, n);
  return out;
}

// What ffprobe says about the first video stream: key=value pairs, frames counted by decoding.
std::map<std::string, std::string> ffprobe(const std::string& path) {
  const std::string out = run(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,pix_fmt,r_frame_rate,avg_frame_rate,nb_read_frames,"
      "color_space,color_range,color_primaries,color_transfer:format=duration -of default=nw=1 '" +
      path + "'");
  std::map<std::string, std::string> values;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    const auto eq = line.find('=');
    if (eq != std::string::npos) values[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return values;
}

// Decodes every frame of a video file with libavcodec into ARGB32 images, honouring the stream's
// colour tags, as a player would.
std::vector<Image> decode_video(const std::string& path) {
  AVFormatContext* format = nullptr;
  REQUIRE(avformat_open_input(&format, path.c_str(), nullptr, nullptr) == 0);
  std::unique_ptr<AVFormatContext*, void (*)(AVFormatContext**)> format_owner(&format,
                                                                              avformat_close_input);
  REQUIRE(avformat_find_stream_info(format, nullptr) >= 0);
  const int stream = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  REQUIRE(stream >= 0);
  const AVCodec* codec = avcodec_find_decoder(format->streams[stream]->codecpar->codec_id);
  REQUIRE(codec != nullptr);
  AVCodecContext* ctx = avcodec_alloc_context3(codec);
  std::unique_ptr<AVCodecContext*, void (*)(AVCodecContext**)> ctx_owner(&ctx,
                                                                         avcodec_free_context);
  REQUIRE(avcodec_parameters_to_context(ctx, format->streams[stream]->codecpar) >= 0);
  ctx->thread_count = 1;
  REQUIRE(avcodec_open2(ctx, codec, nullptr) == 0);
  AVFrame* frame = av_frame_alloc();
  std::unique_ptr<AVFrame*, void (*)(AVFrame**)> frame_owner(&frame, av_frame_free);
  AVPacket* packet = av_packet_alloc();
  std::unique_ptr<AVPacket*, void (*)(AVPacket**)> packet_owner(&packet, av_packet_free);
  std::vector<Image> images;
  const auto receive = [&] {
    while (avcodec_receive_frame(ctx, frame) == 0) {
      Image image(frame->width, frame->height);
      SwsContext* sws = sws_getContext(
          frame->width, frame->height, static_cast<AVPixelFormat>(frame->format), frame->width,
          frame->height, AV_PIX_FMT_RGB32, SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT,
          nullptr, nullptr, nullptr);
      REQUIRE(sws != nullptr);
      const int space = frame->colorspace == AVCOL_SPC_BT709 ? SWS_CS_ITU709 : SWS_CS_DEFAULT;
      const int full = frame->color_range == AVCOL_RANGE_JPEG ? 1 : 0;
      if (static_cast<AVPixelFormat>(frame->format) == AV_PIX_FMT_YUV420P) {
        sws_setColorspaceDetails(sws, sws_getCoefficients(space), full, sws_getCoefficients(space),
                                 1, 0, 1 << 16, 1 << 16);
      }
      std::uint8_t* dst[1] = {reinterpret_cast<std::uint8_t*>(image.pixels.data())};
      const int dst_stride[1] = {image.width * 4};
      sws_scale(sws, frame->data, frame->linesize, 0, frame->height, dst, dst_stride);
      sws_freeContext(sws);
      for (auto& p : image.pixels) p |= 0xFF000000u;
      images.push_back(std::move(image));
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    if (packet->stream_index == stream) {
      REQUIRE(avcodec_send_packet(ctx, packet) == 0);
      receive();
    }
    av_packet_unref(packet);
  }
  avcodec_send_packet(ctx, nullptr);
  receive();
  return images;
}

// A GIF decoded with giflib: the composited canvas after each image, its delay, and file facts.
struct DecodedGif {
  std::vector<Image> frames;
  std::vector<int> delays;  // centiseconds
  std::string version;      // the signature, e.g. "GIF89a"
  bool loops_forever = false;
  int width = 0, height = 0;
};

DecodedGif decode_gif(const std::string& path) {
  int error = 0;
  GifFileType* gif = DGifOpenFileName(path.c_str(), &error);
  REQUIRE(gif != nullptr);
  REQUIRE(DGifSlurp(gif) == GIF_OK);
  DecodedGif out;
  {
    std::ifstream in(path, std::ios::binary);
    out.version.resize(6);
    in.read(out.version.data(), 6);
  }
  out.width = gif->SWidth;
  out.height = gif->SHeight;
  Image canvas(gif->SWidth, gif->SHeight, 0xFFFFFFFFu);
  for (int i = 0; i < gif->ImageCount; ++i) {
    const SavedImage& image = gif->SavedImages[i];
    for (int e = 0; e + 1 < image.ExtensionBlockCount; ++e) {
      const ExtensionBlock& b = image.ExtensionBlocks[e];
      if (b.Function == APPLICATION_EXT_FUNC_CODE && b.ByteCount == 11 &&
          std::string(reinterpret_cast<const char*>(b.Bytes), 11) == "NETSCAPE2.0") {
        const ExtensionBlock& sub = image.ExtensionBlocks[e + 1];
        out.loops_forever =
            sub.ByteCount == 3 && sub.Bytes[0] == 1 && sub.Bytes[1] == 0 && sub.Bytes[2] == 0;
      }
    }
    GraphicsControlBlock gcb{};
    REQUIRE(DGifSavedExtensionToGCB(gif, i, &gcb) == GIF_OK);
    CHECK(gcb.DisposalMode == DISPOSE_DO_NOT);
    const ColorMapObject* map =
        image.ImageDesc.ColorMap ? image.ImageDesc.ColorMap : gif->SColorMap;
    REQUIRE(map != nullptr);
    const GifImageDesc& d = image.ImageDesc;
    for (int y = 0; y < d.Height; ++y) {
      for (int x = 0; x < d.Width; ++x) {
        const int index = image.RasterBits[y * d.Width + x];
        if (index == gcb.TransparentColor) continue;
        REQUIRE(index < map->ColorCount);
        const GifColorType c = map->Colors[index];
        canvas.at(d.Left + x, d.Top + y) =
            0xFF000000u | (std::uint32_t{c.Red} << 16) | (std::uint32_t{c.Green} << 8) | c.Blue;
      }
    }
    out.frames.push_back(canvas);
    out.delays.push_back(gcb.DelayTime);
  }
  DGifCloseFile(gif, &error);
  return out;
}

std::vector<char> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string png_frame(const std::string& dir, int number) {
  char name[32];
  std::snprintf(name, sizeof name, "/frame_%06d.png", number);
  return dir + name;
}

// Solid blocks with known colours, one premultiplied half-transparent, to catch channel swaps and
// alpha mistakes that a mostly white frame would hide.
Image colour_blocks(int width, int height) {
  Image image(width, height);
  const std::uint32_t colours[6] = {
      0xFFFF0000u, 0xFF00FF00u, 0xFF0000FFu, 0xFFFFFF00u, 0x80800000u /* 50% red, premultiplied */,
      0xFF202020u};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) image.at(x, y) = colours[std::min(5, x * 6 / width)];
  }
  return image;
}

// The colour at the centre of block k of colour_blocks().
std::uint32_t block_centre(const Image& image, int k) {
  return image.at((2 * k + 1) * image.width / 12, image.height / 2);
}

void check_close(std::uint32_t actual, std::uint32_t expected, int tolerance) {
  for (int shift : {16, 8, 0}) {
    const int a = static_cast<int>((actual >> shift) & 0xFF);
    const int e = static_cast<int>((expected >> shift) & 0xFF);
    CHECK_MESSAGE(std::abs(a - e) <= tolerance,
                  "channel at bit " << shift << ": got " << a << ", expected " << e);
  }
}

std::string error_of(const AnimationSpec& spec, const EncoderOptions& options = {}) {
  try {
    check_animation_spec(spec, options);
  } catch (const tptdg::Error& e) {
    return e.what();
  }
  return "";
}

AnimationSpec valid_spec(const std::string& output) {
  AnimationSpec spec;
  spec.output = output;
  spec.width = 64;
  spec.height = 48;
  spec.fps = 25;
  spec.frame_count = 3;
  return spec;
}

}  // namespace

TEST_SUITE("frame_sink") {
  TEST_CASE("bt709_yuv420: the SSE2 loop gives the portable loops' bytes, at every width and any alpha") {
    // Widths around the 16-pixel step, odd and even heights; alpha at random (it is ignored).
    std::uint32_t state = 987654321u;
    for (const int w : {1, 2, 15, 16, 17, 31, 32, 33, 47, 1280}) {
      for (const int h : {1, 2, 5, 8}) {
        CAPTURE(w);
        CAPTURE(h);
        Image image(w, h);
        for (auto& p : image.pixels) {
          state = state * 1664525u + 1013904223u;
          p = state;
        }
        image.pixels[0] = 0xFFFFFFFFu;  // the largest sums
        const int cw = (w + 1) / 2, ch = (h + 1) / 2;
        // Strides wider than the rows, filled with a sentinel that must survive.
        const int ys = w + 5, cs = cw + 3;
        std::vector<std::uint8_t> y1(static_cast<std::size_t>(ys * h), 0xA5), y2 = y1;
        std::vector<std::uint8_t> cb1(static_cast<std::size_t>(cs * ch), 0xA5), cb2 = cb1, cr1 = cb1, cr2 = cb1;
        tptdg::render::detail::bt709_yuv420(image.pixels.data(), w, h, {y1.data(), ys, cb1.data(), cs, cr1.data(), cs});
        tptdg::render::detail::bt709_yuv420_portable(image.pixels.data(), w, h,
                                                     {y2.data(), ys, cb2.data(), cs, cr2.data(), cs});
        CHECK(y1 == y2);
        CHECK(cb1 == cb2);
        CHECK(cr1 == cr2);
        CHECK(y1[static_cast<std::size_t>(w)] == 0xA5);
        CHECK(cb1[static_cast<std::size_t>(cw)] == 0xA5);
      }
    }
  }
  TEST_CASE("bt709_yuv420: within 1 of the exact BT.709 limited-range formula, chroma from 2x2 means") {
    // The reference: the formula in doubles, rounded once.
    const double kr = 0.2126, kb = 0.0722, kg = 1.0 - kr - kb;
    const auto luma = [&](double r, double g, double b) { return kr * r + kg * g + kb * b; };
    for (const auto& size : {std::pair{64, 48}, std::pair{37, 21}, std::pair{1, 1}, std::pair{2, 3}}) {
      const int w = size.first, h = size.second;  // (clang 14 cannot capture a structured binding)
      CAPTURE(w);
      CAPTURE(h);
      Image image(w, h);
      std::uint32_t state = 12345u;
      for (auto& p : image.pixels) {
        state = state * 1664525u + 1013904223u;  // every channel value, spread at random
        p = 0xFF000000u | (state >> 8);
      }
      // And the extremes: black, white and the primaries.
      const std::uint32_t extremes[] = {0xFF000000u, 0xFFFFFFFFu, 0xFFFF0000u, 0xFF00FF00u, 0xFF0000FFu};
      for (std::size_t i = 0; i < std::size(extremes) && i < image.pixels.size(); ++i) image.pixels[i] = extremes[i];
      const int cw = (w + 1) / 2, ch = (h + 1) / 2;
      std::vector<std::uint8_t> y(static_cast<std::size_t>(w * h)), cb(static_cast<std::size_t>(cw * ch)), cr(cb.size());
      tptdg::render::detail::bt709_yuv420(image.pixels.data(), w, h, {y.data(), w, cb.data(), cw, cr.data(), cw});
      const auto channel = [&](int x, int row, int shift) {
        return static_cast<double>((image.pixels[static_cast<std::size_t>(row * w + x)] >> shift) & 0xFF);
      };
      int worst = 0;
      for (int row = 0; row < h; ++row) {
        for (int x = 0; x < w; ++x) {
          const double exact = 16.0 + 219.0 / 255.0 * luma(channel(x, row, 16), channel(x, row, 8), channel(x, row, 0));
          worst = std::max(worst, std::abs(y[static_cast<std::size_t>(row * w + x)] - static_cast<int>(std::lround(exact))));
        }
      }
      for (int row = 0; row < ch; ++row) {
        for (int x = 0; x < cw; ++x) {
          double r = 0, g = 0, b = 0;
          for (const int dy : {0, 1}) {
            for (const int dx : {0, 1}) {
              const int px = std::min(2 * x + dx, w - 1), py = std::min(2 * row + dy, h - 1);
              r += channel(px, py, 16) / 4;
              g += channel(px, py, 8) / 4;
              b += channel(px, py, 0) / 4;
            }
          }
          const double l = luma(r, g, b);
          const double exact_cb = 128.0 + 224.0 / 255.0 * (b - l) / (2.0 * (1.0 - kb));
          const double exact_cr = 128.0 + 224.0 / 255.0 * (r - l) / (2.0 * (1.0 - kr));
          const std::size_t i = static_cast<std::size_t>(row * cw + x);
          worst = std::max({worst, std::abs(cb[i] - static_cast<int>(std::lround(exact_cb))),
                            std::abs(cr[i] - static_cast<int>(std::lround(exact_cr)))});
        }
      }
      CHECK(worst <= 1);
    }
    // The ends of the ranges exactly: black 16/128/128, white 235/128/128.
    const std::uint32_t bw[] = {0xFF000000u, 0xFF000000u, 0xFFFFFFFFu, 0xFFFFFFFFu};
    std::uint8_t y[4], cb[2], cr[2];
    tptdg::render::detail::bt709_yuv420(bw, 4, 1, {y, 4, cb, 2, cr, 2});
    CHECK(std::vector<int>(y, y + 4) == std::vector<int>{16, 16, 235, 235});
    CHECK(std::vector<int>(cb, cb + 2) == std::vector<int>{128, 128});
    CHECK(std::vector<int>(cr, cr + 2) == std::vector<int>{128, 128});
  }

  TEST_CASE("make_frame_sink: MP4 decodes to the PNG frames with the right count, size and rate") {
    SuiteDir dir;
    const auto frames = test_frames(60, 640, 360);
    export_frames(dir / "a.mp4", frames, 30.0);
    export_frames(dir / "png", frames, 30.0);

    auto probe = ffprobe(dir / "a.mp4");
    CHECK(probe["codec_name"] == "h264");
    CHECK(probe["pix_fmt"] == "yuv420p");
    CHECK(probe["width"] == "640");
    CHECK(probe["height"] == "360");
    CHECK(probe["nb_read_frames"] == "60");
    CHECK(probe["r_frame_rate"] == "30/1");
    CHECK(probe["avg_frame_rate"] == "30/1");
    CHECK(std::stod(probe["duration"]) == doctest::Approx(2.0).epsilon(1e-6));
    CHECK(probe["color_space"] == "bt709");
    CHECK(probe["color_range"] == "tv");

    // +faststart: the index (moov) comes before the media data (mdat).
    const std::vector<char> bytes = file_bytes(dir / "a.mp4");
    const std::string head(bytes.begin(),
                           bytes.begin() + std::min<std::size_t>(bytes.size(), 4096));
    CHECK(head.find("moov") != std::string::npos);
    CHECK(head.find("moov") < head.find("mdat"));

    const auto decoded = decode_video(dir / "a.mp4");
    REQUIRE(decoded.size() == 60);
    for (int i = 0; i < 60; ++i) CHECK(read_test_pattern_index(decoded[i]) == i);
    for (int i : {0, 17, 59}) {
      const Image png = read_png(png_frame(dir / "png", i + 1));
      const double error = mean_abs_error(decoded[i], png);
      MESSAGE("MP4 frame " << i << ": mean abs error " << error << "/255");
      CHECK(error < 3.0);
    }
  }

  TEST_CASE(
      "make_frame_sink: MP4 keeps colours, channel order and premultiplied alpha over white") {
    SuiteDir dir;
    const std::vector<Image> frames(3, colour_blocks(192, 64));
    export_frames(dir / "c.mp4", frames, 10.0);
    const auto decoded = decode_video(dir / "c.mp4");
    REQUIRE(decoded.size() == 3);
    // Saturated primaries lose a little in limited-range 4:2:0; the half-transparent red block is
    // red at 50% over white: (255, 127, 127).
    const std::uint32_t expected[6] = {0xFF0000u, 0x00FF00u, 0x0000FFu,
                                       0xFFFF00u, 0xFF7F7Fu, 0x202020u};
    for (int k = 0; k < 6; ++k) check_close(block_centre(decoded[1], k), expected[k], 6);
  }

  TEST_CASE("make_frame_sink: MP4 frame rate and duration at fractional rates") {
    SuiteDir dir;
    const auto frames = test_frames(12, 128, 72);
    struct Case {
      double fps;
      const char* rate;
    };
    for (const Case c : {Case{24.0, "24/1"}, Case{29.97, "2997/100"}, Case{12.5, "25/2"}}) {
      CAPTURE(c.fps);
      std::string name = std::to_string(c.fps);  // not "r" + ...: GCC 12 warns falsely (-Wrestrict)
      name.append(".mp4");
      const std::string path = dir / name;
      export_frames(path, frames, c.fps);
      auto probe = ffprobe(path);
      CHECK(probe["nb_read_frames"] == "12");
      CHECK(probe["r_frame_rate"] == c.rate);
      CHECK(probe["avg_frame_rate"] == c.rate);
      CHECK(std::stod(probe["duration"]) == doctest::Approx(12.0 / c.fps).epsilon(1e-3));
    }
  }

  TEST_CASE("make_frame_sink: MP4 hold repeats the last frame for the hold time") {
    SuiteDir dir;
    const auto frames = test_frames(10, 160, 90);
    const AnimationSummary summary = export_frames(dir / "h.mp4", frames, 10.0, 1.0);
    CHECK(summary.frames_written == 20);
    CHECK(summary.duration_seconds == doctest::Approx(2.0));
    auto probe = ffprobe(dir / "h.mp4");
    CHECK(probe["nb_read_frames"] == "20");
    CHECK(std::stod(probe["duration"]) == doctest::Approx(2.0).epsilon(1e-6));
    const auto decoded = decode_video(dir / "h.mp4");
    REQUIRE(decoded.size() == 20);
    for (int i = 9; i < 20; ++i) CHECK(read_test_pattern_index(decoded[i]) == 9);
    CHECK(mean_abs_error(decoded[19], frames[9]) < 3.0);
  }

  TEST_CASE("make_frame_sink: MP4 is deterministic") {
    SuiteDir dir;
    const auto frames = test_frames(30, 320, 180);
    export_frames(dir / "a.mp4", frames, 30.0);
    export_frames(dir / "b.mp4", frames, 30.0);
    const auto a = decode_video(dir / "a.mp4");
    const auto b = decode_video(dir / "b.mp4");
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i) CHECK(a[i].pixels == b[i].pixels);
    // With a fixed x264 thread count the files are byte-identical too.
    CHECK(file_bytes(dir / "a.mp4") == file_bytes(dir / "b.mp4"));
  }

  TEST_CASE("make_frame_sink: GIF decodes to the PNG frames, loops forever, delays add up") {
    SuiteDir dir;
    const auto frames = test_frames(45, 640, 360);
    export_frames(dir / "a.gif", frames, 30.0);
    export_frames(dir / "png", frames, 30.0);

    const DecodedGif gif = decode_gif(dir / "a.gif");
    CHECK(gif.version == "GIF89a");
    CHECK(gif.loops_forever);
    CHECK(gif.width == 640);
    CHECK(gif.height == 360);
    REQUIRE(gif.frames.size() == 45);
    int total = 0;
    for (const int d : gif.delays) {
      CHECK((d == 3 || d == 4));  // 100/30 cs, rounding distributed
      total += d;
    }
    CHECK(total == 150);  // 45 frames at 30 fps = 1.5 s exactly
    for (int i = 0; i < 45; ++i) CHECK(read_test_pattern_index(gif.frames[i]) == i);
    for (int i : {0, 1, 22, 44}) {
      const Image png = read_png(png_frame(dir / "png", i + 1));
      const double error = mean_abs_error(gif.frames[i], png);
      MESSAGE("GIF frame " << i << ": mean abs error " << error << "/255");
      CHECK(error < 1.0);
    }

    auto probe = ffprobe(dir / "a.gif");
    CHECK(probe["codec_name"] == "gif");
    CHECK(probe["nb_read_frames"] == "45");
    CHECK(std::stod(probe["duration"]) == doctest::Approx(1.5).epsilon(1e-6));
    // FFmpeg's own GIF decoder agrees with giflib's picture.
    const auto ffmpeg_frames = decode_video(dir / "a.gif");
    REQUIRE(ffmpeg_frames.size() == 45);
    CHECK(mean_abs_error(ffmpeg_frames[44], gif.frames[44]) < 0.01);
  }

  TEST_CASE(
      "make_frame_sink: GIF keeps colours, channel order and premultiplied alpha over white") {
    SuiteDir dir;
    const std::vector<Image> frames(2, colour_blocks(192, 64));
    export_frames(dir / "c.gif", frames, 10.0);
    const DecodedGif gif = decode_gif(dir / "c.gif");
    REQUIRE(gif.frames.size() == 1);  // identical frames merge into one longer frame
    CHECK(gif.delays[0] == 20);
    const std::uint32_t expected[6] = {0xFF0000u, 0x00FF00u, 0x0000FFu,
                                       0xFFFF00u, 0xFF7F7Fu, 0x202020u};
    for (int k = 0; k < 6; ++k) check_close(block_centre(gif.frames[0], k), expected[k], 0);
  }

  TEST_CASE("make_frame_sink: GIF delays stay exact at rates that are not whole centiseconds") {
    SuiteDir dir;
    const auto frames = test_frames(20, 96, 64);
    for (const double fps : {7.0, 24.0, 50.0, 0.7}) {
      CAPTURE(fps);
      std::string name = std::to_string(fps);  // not "d" + ...: GCC 12 warns falsely (-Wrestrict)
      name.append(".gif");
      const std::string path = dir / name;
      export_frames(path, frames, fps);
      const DecodedGif gif = decode_gif(path);
      REQUIRE(gif.frames.size() == 20);
      long long total = 0;
      for (std::size_t k = 0; k < gif.delays.size(); ++k) {
        total += gif.delays[k];
        // Each frame starts at the centisecond nearest its exact time.
        CHECK(total == std::llround(100.0 * static_cast<double>(k + 1) / fps));
        CHECK(gif.delays[k] >= 2);
      }
    }
  }

  TEST_CASE("make_frame_sink: GIF hold and repeated frames lengthen the last delay") {
    SuiteDir dir;
    auto frames = test_frames(5, 96, 64);
    frames[3] = frames[2];  // a still moment mid-animation
    export_frames(dir / "h.gif", frames, 10.0, 1.0);
    const DecodedGif gif = decode_gif(dir / "h.gif");
    REQUIRE(gif.frames.size() == 4);
    CHECK(gif.delays == std::vector<int>{10, 10, 20, 110});
    CHECK(mean_abs_error(gif.frames[3], frames[4]) < 1.0);

    // A hold longer than the 655.35 s a GIF delay can hold continues with invisible frames.
    const std::vector<Image> one(1, frames[0]);
    export_frames(dir / "long.gif", one, 1.0, 700.0);
    const DecodedGif long_gif = decode_gif(dir / "long.gif");
    long long total = 0;
    for (const int d : long_gif.delays) total += d;
    CHECK(total == 70100);
    CHECK(long_gif.frames.size() == 2);
    CHECK(long_gif.frames.back().pixels == long_gif.frames.front().pixels);
  }

  TEST_CASE("make_frame_sink: GIF is deterministic") {
    SuiteDir dir;
    const auto frames = test_frames(20, 320, 180);
    export_frames(dir / "a.gif", frames, 20.0);
    export_frames(dir / "b.gif", frames, 20.0);
    CHECK(file_bytes(dir / "a.gif") == file_bytes(dir / "b.gif"));
  }

  TEST_CASE("make_frame_sink: outputs get the mode of a normal file under the umask") {
    SuiteDir dir;
    const auto frames = test_frames(2, 64, 48);
    const mode_t old = ::umask(027);
    export_frames(dir / "m.gif", frames, 10.0);
    export_frames(dir / "m.mp4", frames, 10.0);
    export_frames(dir / "m", frames, 10.0);
    ::umask(old);
    struct stat st {};
    REQUIRE(::stat((dir / "m.gif").c_str(), &st) == 0);
    CHECK((st.st_mode & 07777) == 0640);  // giflib alone would make it 0600
    REQUIRE(::stat((dir / "m.mp4").c_str(), &st) == 0);
    CHECK((st.st_mode & 07777) == 0640);
    REQUIRE(::stat((dir / "m").c_str(), &st) == 0);
    CHECK((st.st_mode & 07777) == 0750);
    REQUIRE(::stat(png_frame(dir / "m", 1).c_str(), &st) == 0);
    CHECK((st.st_mode & 07777) == 0640);
  }

  TEST_CASE(
      "make_frame_sink: PNG frames are numbered from 1, exact, hold-linked and byte-identical") {
    SuiteDir dir;
    const auto frames = test_frames(4, 160, 90);
    const AnimationSummary summary = export_frames(dir / "f/", frames, 10.0, 0.3);
    CHECK(summary.frames_written == 7);
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir / "f"))
      names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    CHECK(names == std::vector<std::string>{"frame_000001.png", "frame_000002.png",
                                            "frame_000003.png", "frame_000004.png",
                                            "frame_000005.png", "frame_000006.png",
                                            "frame_000007.png"});
    for (int i = 0; i < 4; ++i)
      CHECK(read_png(png_frame(dir / "f", i + 1)).pixels == frames[i].pixels);
    for (int n = 5; n <= 7; ++n) {
      CHECK(file_bytes(png_frame(dir / "f", n)) == file_bytes(png_frame(dir / "f", 4)));
    }
    struct stat st {};
    REQUIRE(::stat(png_frame(dir / "f", 4).c_str(), &st) == 0);
    CHECK(st.st_nlink == 4);  // the hold costs hard links, not encodes

    export_frames(dir / "g", frames, 10.0, 0.3);
    for (int n = 1; n <= 7; ++n)
      CHECK(file_bytes(png_frame(dir / "f", n)) == file_bytes(png_frame(dir / "g", n)));
  }

  TEST_CASE("make_frame_sink: PNG frames replace an earlier frame directory as a whole") {
    SuiteDir dir;
    export_frames(dir / "f", test_frames(5, 64, 48), 10.0);
    export_frames(dir / "f", test_frames(2, 64, 48), 10.0);
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir / "f"))
      names.push_back(e.path().filename().string());
    CHECK(names.size() == 2);
    CHECK(dir.entries() == std::vector<std::string>{"f"});  // no temporaries left over

    std::ofstream(dir / "f/notes.txt") << "mine";
    CHECK_THROWS_WITH_AS(export_frames(dir / "f", test_frames(2, 64, 48), 10.0),
                         doctest::Contains("notes.txt"), tptdg::Error);
    CHECK(fs::exists(dir / "f/notes.txt"));
  }

  TEST_CASE("make_frame_sink: a failure mid-run leaves no output and says so") {
    SuiteDir dir;
    for (const std::string name : {"x.mp4", "x.gif", "x"}) {
      CAPTURE(name);
      AnimationSpec spec = valid_spec(dir / name);
      spec.frame_count = 10;
      AnimationOptions options;
      options.quiet = true;
      CHECK_THROWS_WITH_AS(export_animation(
                               spec,
                               [&](int i, Image& frame) {
                                 if (i == 6) throw std::runtime_error("boom");
                                 draw_test_pattern(frame, i, 10);
                               },
                               options),
                           doctest::Contains("' not written"), EncodeError);
      CHECK(dir.entries().empty());
    }
  }

  TEST_CASE("make_frame_sink: an unwritable output is rejected before drawing") {
    SuiteDir dir;
    // Root may write anywhere access() asks about, but not under /sys; /proc/1 is read-only for
    // all.
    if (::geteuid() == 0) {
      CHECK_THROWS_WITH_AS(make_frame_sink(valid_spec("/proc/1/x.mp4")),
                           doctest::Contains("is not writable"), tptdg::Error);
      for (const std::string path : {"/sys/x.mp4", "/sys/x.gif", "/sys/x/"}) {
        CAPTURE(path);
        CHECK_THROWS_WITH_AS(make_frame_sink(valid_spec(path)), doctest::Contains("cannot write"),
                             tptdg::Error);
      }
    } else {
      fs::create_directory(dir / "ro");
      fs::permissions(dir / "ro", fs::perms::owner_read | fs::perms::owner_exec);
      CHECK_THROWS_WITH_AS(make_frame_sink(valid_spec(dir / "ro/x.gif")),
                           doctest::Contains("is not writable"), tptdg::Error);
      fs::permissions(dir / "ro", fs::perms::owner_all);
    }
  }

  TEST_CASE("check_animation_spec: rejects bad input with one-line messages") {
    SuiteDir dir;
    const auto with = [&](auto change, const std::string& output = "") {
      AnimationSpec spec = valid_spec(output.empty() ? dir / "a.mp4" : output);
      change(spec);
      return error_of(spec);
    };
    const auto none = [](AnimationSpec&) {};
    CHECK(with(none).empty());
    CHECK(with(none, dir / "A.GIF").empty());
    CHECK(with(none, dir / "frames").empty());
    CHECK(with(none, dir / "frames.v2/").empty());

    SUBCASE("output") {
      CHECK(with(none, dir / "a.avi")
                .find("unknown extension '.avi'; use a .mp4 or .gif file, or a directory") !=
            std::string::npos);
      CHECK(with(none, "x").empty());
      CHECK(with([](AnimationSpec& s) { s.output.clear(); }).find("empty") != std::string::npos);
      CHECK(with(none, dir / "missing/a.mp4")
                .find("directory '" + (dir / "missing") + "' does not exist") != std::string::npos);
      CHECK(with(none, dir / "missing/frames/").find("does not exist") != std::string::npos);
      fs::create_directory(dir / "d.gif");
      CHECK(with(none, dir / "d.gif").find("is a directory; give a file name ending in .gif") !=
            std::string::npos);
      std::ofstream(dir / "plain") << "x";
      CHECK(with(none, dir / "plain").find("exists and is not a directory") != std::string::npos);
      CHECK(with(none, ".").find("names no frame directory") != std::string::npos);
      CHECK(with(none, "/").find("names no frame directory") != std::string::npos);
    }
    SUBCASE("size") {
      CHECK(with([](AnimationSpec& s) { s.width = 65; })
                .find("MP4 (H.264, yuv420p) needs an even frame size, got 65x48 px; use even width "
                      "and height, e.g. 66x48") != std::string::npos);
      CHECK(with([](AnimationSpec& s) { s.height = 47; }).find("even frame size") !=
            std::string::npos);
      CHECK(with([](AnimationSpec& s) { s.width = 0; }).find("out of range") != std::string::npos);
      CHECK(with([](AnimationSpec& s) { s.height = -2; }).find("out of range") !=
            std::string::npos);
      CHECK(with([](AnimationSpec& s) { s.width = 20000; }).find("out of range") !=
            std::string::npos);
      CHECK(with([](AnimationSpec& s) { s.width = 65; }, dir / "odd.gif")
                .empty());  // only MP4 needs even sizes
      CHECK(with([](AnimationSpec& s) { s.width = 65; }, dir / "odd").empty());
    }
    SUBCASE("fps") {
      for (const double fps : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
        CAPTURE(fps);
        CHECK(with([&](AnimationSpec& s) { s.fps = fps; }).find("use a finite frame rate > 0") !=
              std::string::npos);
      }
      CHECK(with([](AnimationSpec& s) { s.fps = 2000; }).find("too high") != std::string::npos);
      CHECK(with([](AnimationSpec& s) { s.fps = 60; }, dir / "a.gif")
                .find("use at most 50 fps, or .mp4") != std::string::npos);
      CHECK(with([](AnimationSpec& s) { s.fps = 60; }).empty());
    }
    SUBCASE("frames and hold") {
      CHECK(with([](AnimationSpec& s) { s.frame_count = 0; }) ==
            "animation has 0 frames; it needs at least 1 frame");
      CHECK(with([](AnimationSpec& s) { s.frame_count = -3; }).find("at least 1 frame") !=
            std::string::npos);
      CHECK(with([](AnimationSpec& s) {
              s.hold_seconds = -1;
            }).find("use a finite number of seconds >= 0") != std::string::npos);
      CHECK(with([](AnimationSpec& s) { s.hold_seconds = std::nan(""); }).find("seconds >= 0") !=
            std::string::npos);
      CHECK(with([](AnimationSpec& s) { s.hold_seconds = 1e9; }).find("over the limit animation_seconds") !=
            std::string::npos);
    }
    SUBCASE("encoder options") {
      const AnimationSpec spec = valid_spec(dir / "a.mp4");
      EncoderOptions bad;
      bad.crf = 60;
      CHECK(error_of(spec, bad).find("crf 60 is out of range") != std::string::npos);
      bad = {};
      bad.preset = "warp";
      CHECK(error_of(spec, bad).find("preset 'warp' is unknown") != std::string::npos);
      bad = {};
      bad.threads = 0;
      CHECK(error_of(spec, bad).find("threads 0 is out of range") != std::string::npos);
    }
    // Every message is one line.
    for (const std::string& m :
         {with([](AnimationSpec& s) { s.width = 65; }), with(none, dir / "a.avi")}) {
      CHECK(m.find('\n') == std::string::npos);
    }
  }

  TEST_CASE("hold_frame_count: rounds the hold to frames and keeps a short hold") {
    AnimationSpec spec = valid_spec("a.mp4");
    spec.fps = 30;
    CHECK(hold_frame_count(spec) == 0);
    spec.hold_seconds = 2.0;
    CHECK(hold_frame_count(spec) == 60);
    spec.hold_seconds = 0.001;
    CHECK(hold_frame_count(spec) == 1);
  }

  TEST_CASE("write_frame: rejects a frame of the wrong size") {
    SuiteDir dir;
    for (const std::string name : {"s.mp4", "s.gif", "s"}) {
      const auto sink = make_frame_sink(valid_spec(dir / name));
      CHECK_THROWS_WITH_AS(sink->write_frame(Image(32, 32)), doctest::Contains("expected 64x48"),
                           tptdg::Error);
    }
    CHECK(dir.entries().empty());  // destroyed uncommitted: temporaries gone
  }

}  // TEST_SUITE
