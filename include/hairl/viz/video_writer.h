// Frames to an MP4 (H.264) and, optionally, a folder of PNGs, through
// Debian's ffmpeg.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace hairl {

class VideoWriter {
 public:
  // Starts ffmpeg writing `mp4` (and frames_dir/frame_00001.png, ... when
  // frames_dir is not empty, made if missing); throws std::runtime_error
  // when it cannot. The video goes to MP4.partial, renamed to `mp4` by a
  // successful close(): a file at `mp4` is always whole.
  VideoWriter(const std::string& mp4, int width, int height, double fps,
              const std::string& frames_dir = "");
  ~VideoWriter();  // without close(): stops ffmpeg, removes MP4.partial
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // One frame: width x height RGB bytes, the top row first.
  void add(const std::vector<uint8_t>& rgb);
  // Waits for ffmpeg; throws std::runtime_error naming its failure.
  void close();
  int frames() const { return frames_; }

 private:
  std::string mp4_, partial_, log_;
  size_t frame_bytes_;
  FILE* pipe_ = nullptr;
  int frames_ = 0;
};

}  // namespace hairl
