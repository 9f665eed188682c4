#include "hairl/viz/video_writer.h"

#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace hairl {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

VideoWriter::VideoWriter(const std::string& mp4, int width, int height,
                         double fps, const std::string& frames_dir)
    : mp4_(mp4),
      partial_(mp4 + ".partial"),
      log_(mp4 + ".ffmpeg.log"),
      frame_bytes_(3 * static_cast<size_t>(width) * height) {
  if (width % 2 || height % 2) {
    throw std::runtime_error("an MP4's frame size must be even; got " +
                             std::to_string(width) + "x" +
                             std::to_string(height));
  }
  std::ostringstream command;
  command << "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " << width
          << "x" << height << " -r " << fps
          << " -i - -map 0 -c:v libx264 -pix_fmt yuv420p -preset veryfast "
          << "-f mp4 " << quoted(partial_);
  if (!frames_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(frames_dir, error);
    if (error) {
      throw std::runtime_error("cannot make the frames folder '" + frames_dir +
                               "': " + error.message());
    }
    command << " -map 0 " << quoted(frames_dir + "/frame_%05d.png");
  }
  command << " 2> " << quoted(log_);
  pipe_ = popen(command.str().c_str(), "w");
  if (pipe_ == nullptr) {
    throw std::runtime_error("cannot start ffmpeg (install Debian's ffmpeg)");
  }
}

VideoWriter::~VideoWriter() {
  if (pipe_ == nullptr) return;
  pclose(pipe_);  // not closed: an error cut the video short
  std::remove(partial_.c_str());
}

void VideoWriter::add(const std::vector<uint8_t>& rgb) {
  if (rgb.size() != frame_bytes_) {
    throw std::runtime_error("a frame has " + std::to_string(rgb.size()) +
                             " bytes; expected " +
                             std::to_string(frame_bytes_));
  }
  if (std::fwrite(rgb.data(), 1, rgb.size(), pipe_) != rgb.size()) {
    throw std::runtime_error("ffmpeg stopped taking frames for '" + mp4_ +
                             "' (see " + log_ + ")");
  }
  ++frames_;
}

void VideoWriter::close() {
  if (pipe_ == nullptr) return;
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  std::ifstream log(log_);
  const std::string errors((std::istreambuf_iterator<char>(log)),
                           std::istreambuf_iterator<char>());
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::remove(partial_.c_str());
    throw std::runtime_error(
        "ffmpeg could not write '" + mp4_ + "'" +
        (WIFEXITED(status) && WEXITSTATUS(status) == 127
             ? std::string(": ffmpeg is not installed (Debian's ffmpeg)")
             : ": " + errors));
  }
  std::remove(log_.c_str());
  if (std::rename(partial_.c_str(), mp4_.c_str()) != 0) {
    std::remove(partial_.c_str());
    throw std::runtime_error("cannot write '" + mp4_ +
                             "': " + std::strerror(errno));
  }
}

}  // namespace hairl
