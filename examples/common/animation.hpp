#pragma once
/// @file
/// Animated rollouts: frames from a `Canvas` written as a GIF (giflib, fixed 256-colour palette) or
/// as an MP4 (raw frames piped to `ffmpeg`, when it is on PATH). `AnimationWriter` picks by the
/// file's extension.

#include <gif_lib.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <udil/core/errors.hpp>
#include "common/render.hpp"

namespace udil::examples {

/// True when `path` names a still image (ends in .png): the render commands then write one frame.
inline bool is_png_path(const std::string& path) { return path.ends_with(".png"); }

/// True when an `ffmpeg` executable is found on PATH.
inline bool ffmpeg_available() { return std::system("command -v ffmpeg >/dev/null 2>&1") == 0; }

/// Writes frames into an animated, looping GIF. The palette is a fixed 6x6x6 colour cube plus 40
/// greys, so every frame maps without per-frame quantisation and the output is deterministic.
class GifWriter {
 public:
  /// Opens `path` for `width` x `height` frames shown `delay_cs` hundredths of a second each.
  GifWriter(const std::string& path, int width, int height, int delay_cs)
      : path_(path), width_(width), height_(height), delay_cs_(delay_cs) {
    if (width <= 0 || height <= 0 || width > 65535 || height > 65535)
      throw InvalidArgument("GifWriter: frame size must be in [1, 65535], got " +
                            std::to_string(width) + " x " + std::to_string(height));
    if (delay_cs < 0 || delay_cs > 65535)
      throw InvalidArgument("GifWriter: delay_cs must be in [0, 65535], got " +
                            std::to_string(delay_cs));
    int error = 0;
    gif_ = EGifOpenFileName(path.c_str(), false, &error);
    if (gif_ == nullptr)
      throw FileError(path, std::string("cannot open GIF: ") + GifErrorString(error));
    EGifSetGifVersion(gif_, true);
    ColorMapObject* map = GifMakeMapObject(256, nullptr);
    if (map == nullptr) fail("out of memory for the palette");
    for (int i = 0; i < 216; ++i) {
      map->Colors[i].Red = static_cast<GifByteType>(51 * (i / 36));
      map->Colors[i].Green = static_cast<GifByteType>(51 * ((i / 6) % 6));
      map->Colors[i].Blue = static_cast<GifByteType>(51 * (i % 6));
    }
    for (int i = 0; i < 40; ++i) {
      const auto v = static_cast<GifByteType>((i + 1) * 255 / 41);
      map->Colors[216 + i] = {v, v, v};
    }
    const int status = EGifPutScreenDesc(gif_, width, height, 8, 0, map);
    GifFreeMapObject(map);
    if (status == GIF_ERROR) fail("cannot write the screen descriptor");
    // NETSCAPE2.0 application extension: loop forever.
    const unsigned char app[] = "NETSCAPE2.0";
    const unsigned char loop[] = {1, 0, 0};
    if (EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
        EGifPutExtensionBlock(gif_, 11, app) == GIF_ERROR ||
        EGifPutExtensionBlock(gif_, 3, loop) == GIF_ERROR ||
        EGifPutExtensionTrailer(gif_) == GIF_ERROR)
      fail("cannot write the loop extension");
  }
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;
  ~GifWriter() {
    if (gif_ != nullptr) EGifCloseFile(gif_, nullptr);
  }

  /// Appends one frame; the canvas must have the writer's size.
  void add_frame(const Canvas& canvas) {
    if (gif_ == nullptr) throw InvalidArgument("GifWriter: add_frame after close (" + path_ + ")");
    if (canvas.width() != width_ || canvas.height() != height_)
      throw InvalidArgument("GifWriter: frame is " + std::to_string(canvas.width()) + " x " +
                            std::to_string(canvas.height()) + ", the animation is " +
                            std::to_string(width_) + " x " + std::to_string(height_));
    const std::vector<std::uint8_t> rgb = canvas.rgb();
    const unsigned char control[4] = {0, static_cast<unsigned char>(delay_cs_ & 0xff),
                                      static_cast<unsigned char>(delay_cs_ >> 8), 0};
    if (EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, 4, control) == GIF_ERROR)
      fail("cannot write a frame's delay");
    if (EGifPutImageDesc(gif_, 0, 0, width_, height_, false, nullptr) == GIF_ERROR)
      fail("cannot write a frame descriptor");
    std::vector<GifPixelType> line(static_cast<std::size_t>(width_));
    for (int y = 0; y < height_; ++y) {
      for (int x = 0; x < width_; ++x) {
        const std::size_t k = (static_cast<std::size_t>(y) * width_ + x) * 3;
        line[static_cast<std::size_t>(x)] = palette_index(rgb[k], rgb[k + 1], rgb[k + 2]);
      }
      if (EGifPutLine(gif_, line.data(), width_) == GIF_ERROR) fail("cannot write pixels");
    }
  }

  /// Finishes the file. Called by the destructor if not called before (errors are then lost).
  void close() {
    if (gif_ == nullptr) return;
    int error = 0;
    const int status = EGifCloseFile(gif_, &error);
    gif_ = nullptr;
    if (status == GIF_ERROR)
      throw FileError(path_, std::string("cannot close GIF: ") + GifErrorString(error));
  }

 private:
  // Nearest palette entry: the colour cube, or a grey when the pixel is (almost) neutral.
  static GifPixelType palette_index(int r, int g, int b) {
    const int lo = std::min({r, g, b}), hi = std::max({r, g, b});
    if (hi - lo < 8) {
      const int grey = (r + g + b) / 3;
      const int i = (grey * 41 + 127) / 255 - 1;  // inverse of (i + 1) * 255 / 41
      if (i >= 0 && i < 40) return static_cast<GifPixelType>(216 + i);
    }
    const auto q = [](int v) { return (v + 25) / 51; };
    return static_cast<GifPixelType>(36 * q(r) + 6 * q(g) + q(b));
  }

  [[noreturn]] void fail(const std::string& what) {
    const int code = gif_ != nullptr ? gif_->Error : 0;
    if (gif_ != nullptr) EGifCloseFile(gif_, nullptr);
    gif_ = nullptr;
    throw FileError(
        path_, what + " (" + (GifErrorString(code) ? GifErrorString(code) : "giflib error") + ")");
  }

  std::string path_;
  int width_;
  int height_;
  int delay_cs_;
  GifFileType* gif_ = nullptr;
};

/// Writes frames into an H.264 MP4 by piping raw RGB frames to `ffmpeg` (must be on PATH).
class Mp4Writer {
 public:
  /// Starts ffmpeg writing `path` at `fps` frames per second. Throws FileError when it cannot.
  Mp4Writer(const std::string& path, int width, int height, int fps)
      : path_(path), width_(width), height_(height) {
    if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0)
      throw InvalidArgument("Mp4Writer: frame size must be positive and even (yuv420p), got " +
                            std::to_string(width) + " x " + std::to_string(height));
    if (fps <= 0)
      throw InvalidArgument("Mp4Writer: fps must be positive, got " + std::to_string(fps));
    if (path.find('\'') != std::string::npos)
      throw InvalidArgument("Mp4Writer: the path must not contain a single quote: " + path);
    const std::string command = "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " +
                                std::to_string(width) + "x" + std::to_string(height) + " -r " +
                                std::to_string(fps) + " -i - -pix_fmt yuv420p -c:v libx264 '" +
                                path + "'";
    pipe_ = popen(command.c_str(), "w");
    if (pipe_ == nullptr) throw FileError(path, "cannot start ffmpeg");
  }
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;
  ~Mp4Writer() {
    if (pipe_ != nullptr) pclose(pipe_);
  }

  /// Appends one frame; the canvas must have the writer's size.
  void add_frame(const Canvas& canvas) {
    if (pipe_ == nullptr) throw InvalidArgument("Mp4Writer: add_frame after close (" + path_ + ")");
    if (canvas.width() != width_ || canvas.height() != height_)
      throw InvalidArgument("Mp4Writer: frame size differs from the animation's");
    const std::vector<std::uint8_t> rgb = canvas.rgb();
    if (std::fwrite(rgb.data(), 1, rgb.size(), pipe_) != rgb.size())
      throw FileError(path_, "ffmpeg stopped accepting frames");
  }

  /// Waits for ffmpeg to finish the file. Throws FileError when ffmpeg failed.
  void close() {
    if (pipe_ == nullptr) return;
    const int status = pclose(pipe_);
    pipe_ = nullptr;
    if (status != 0)
      throw FileError(path_, "ffmpeg failed (exit status " + std::to_string(status) + ")");
  }

 private:
  std::string path_;
  int width_;
  int height_;
  std::FILE* pipe_ = nullptr;
};

/// A GIF or MP4 writer chosen by the path's extension (".gif" or ".mp4").
class AnimationWriter {
 public:
  /// Opens `path`; `fps` frames per second. ".mp4" requires ffmpeg on PATH (FileError otherwise).
  AnimationWriter(const std::string& path, int width, int height, int fps) {
    if (fps <= 0)
      throw InvalidArgument("AnimationWriter: fps must be positive, got " + std::to_string(fps));
    if (path.ends_with(".gif")) {
      gif_ = std::make_unique<GifWriter>(path, width, height, (100 + fps / 2) / fps);
    } else if (path.ends_with(".mp4")) {
      if (!ffmpeg_available()) throw FileError(path, "writing MP4 needs ffmpeg on PATH; use .gif");
      mp4_ = std::make_unique<Mp4Writer>(path, width, height, fps);
    } else {
      throw InvalidArgument("AnimationWriter: the file must end in .gif or .mp4 (or .png for a "
                            "still image): " + path);
    }
  }

  /// Appends one frame.
  void add_frame(const Canvas& canvas) {
    if (gif_)
      gif_->add_frame(canvas);
    else
      mp4_->add_frame(canvas);
  }

  /// Finishes the file.
  void close() {
    if (gif_)
      gif_->close();
    else
      mp4_->close();
  }

 private:
  std::unique_ptr<GifWriter> gif_;
  std::unique_ptr<Mp4Writer> mp4_;
};

}  // namespace udil::examples
