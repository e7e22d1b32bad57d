#include "oneshot_calib/odometry/track_file.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

constexpr char kMagic[8] = {'O', 'S', 'C', 'T', 'R', 'A', 'C', 'K'};
constexpr size_t kObservationBytes = 20;  // id + 4 floats

/// FNV-1a, 64 bit, of a byte range.
std::uint64_t fnv1a(const unsigned char* bytes, size_t count) {
  std::uint64_t hash = 14695981039346656037ull;
  for (size_t i = 0; i < count; ++i) {
    hash ^= bytes[i];
    hash *= 1099511628211ull;
  }
  return hash;
}

/// Little-endian byte writer.
class ByteWriter {
 public:
  void bytes(const void* data, size_t count) {
    const auto* p = static_cast<const unsigned char*>(data);
    buffer_.insert(buffer_.end(), p, p + count);
  }
  void u32(std::uint32_t value) { unsigned_le(value, 4); }
  void u64(std::uint64_t value) { unsigned_le(value, 8); }
  void f32(float value) {
    std::uint32_t bits;
    std::memcpy(&bits, &value, 4);
    u32(bits);
  }
  void f64(double value) {
    std::uint64_t bits;
    std::memcpy(&bits, &value, 8);
    u64(bits);
  }
  const std::vector<unsigned char>& buffer() const { return buffer_; }

 private:
  void unsigned_le(std::uint64_t value, int count) {
    for (int i = 0; i < count; ++i) buffer_.push_back(static_cast<unsigned char>(value >> (8 * i)));
  }
  std::vector<unsigned char> buffer_;
};

/// Little-endian byte reader over a file's content; throws IoError "PATH: truncated".
class ByteReader {
 public:
  ByteReader(const std::string& path, const std::vector<unsigned char>& data, size_t end)
      : path_(path), data_(data), end_(end) {}
  void bytes(void* out, size_t count) {
    need(count);
    std::memcpy(out, data_.data() + pos_, count);
    pos_ += count;
  }
  std::uint32_t u32() { return static_cast<std::uint32_t>(unsigned_le(4)); }
  std::uint64_t u64() { return unsigned_le(8); }
  float f32() {
    const std::uint32_t bits = u32();
    float value;
    std::memcpy(&value, &bits, 4);
    return value;
  }
  double f64() {
    const std::uint64_t bits = u64();
    double value;
    std::memcpy(&value, &bits, 8);
    return value;
  }
  size_t remaining() const { return end_ - pos_; }

 private:
  void need(size_t count) const {
    if (count > remaining()) throw IoError(path_ + ": truncated track file");
  }
  std::uint64_t unsigned_le(int count) {
    need(static_cast<size_t>(count));
    std::uint64_t value = 0;
    for (int i = 0; i < count; ++i) value |= static_cast<std::uint64_t>(data_[pos_ + i]) << (8 * i);
    pos_ += static_cast<size_t>(count);
    return value;
  }
  const std::string& path_;
  const std::vector<unsigned char>& data_;
  size_t end_;
  size_t pos_ = 0;
};

void checkIdsIncrease(const TrackedFrame& frame, size_t index, const std::string& context) {
  for (size_t i = 1; i < frame.size(); ++i) {
    if (frame[i].track_id <= frame[i - 1].track_id) {
      throw InvalidInputError(context + ": frame " + std::to_string(index) + " has track ids out of order");
    }
  }
}

}  // namespace

void writeTrackFile(const std::string& path, const TrackSet& tracks) {
  ByteWriter out;
  out.bytes(kMagic, sizeof(kMagic));
  out.u32(kTrackFileVersion);
  out.u32(static_cast<std::uint32_t>(tracks.size_rect_px.width));
  out.u32(static_cast<std::uint32_t>(tracks.size_rect_px.height));
  for (const auto* P : {&tracks.P_rect_00, &tracks.P_rect_01}) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) out.f64((*P)(r, c));
    }
  }
  out.u32(static_cast<std::uint32_t>(tracks.frames.size()));
  for (size_t k = 0; k < tracks.frames.size(); ++k) {
    checkIdsIncrease(tracks.frames[k], k, path);
    out.u32(static_cast<std::uint32_t>(tracks.frames[k].size()));
    for (const StereoObservation& o : tracks.frames[k]) {
      out.u32(o.track_id);
      for (const float value : {o.u_left_px, o.v_left_px, o.u_right_px, o.v_right_px}) out.f32(value);
    }
  }
  out.u64(fnv1a(out.buffer().data(), out.buffer().size()));
  std::ofstream file(path, std::ios::binary);
  if (!file) throw IoError(path + ": cannot open for writing");
  file.write(reinterpret_cast<const char*>(out.buffer().data()), static_cast<std::streamsize>(out.buffer().size()));
  file.close();
  if (!file) throw IoError(path + ": write failed");
}

TrackSet readTrackFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw IoError(path + ": cannot open track file");
  const std::vector<unsigned char> data((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (data.size() < sizeof(kMagic) || std::memcmp(data.data(), kMagic, sizeof(kMagic)) != 0) {
    throw IoError(path + ": not a track file (no OSCTRACK header)");
  }
  if (data.size() < sizeof(kMagic) + 4 + 8) throw IoError(path + ": truncated track file");
  const size_t body_end = data.size() - 8;
  ByteReader in(path, data, body_end);
  char magic[sizeof(kMagic)];
  in.bytes(magic, sizeof(magic));
  const std::uint32_t version = in.u32();
  if (version != kTrackFileVersion) {
    throw IoError(path + ": track file version " + std::to_string(version) + ", this build reads version " +
                  std::to_string(kTrackFileVersion) + " (run the front end again)");
  }
  std::uint64_t stored = 0;
  for (int i = 0; i < 8; ++i) stored |= static_cast<std::uint64_t>(data[body_end + i]) << (8 * i);
  if (stored != fnv1a(data.data(), body_end)) {
    throw IoError(path + ": checksum mismatch, the track file is corrupt or truncated");
  }
  TrackSet tracks;
  tracks.size_rect_px.width = static_cast<int>(in.u32());
  tracks.size_rect_px.height = static_cast<int>(in.u32());
  for (auto* P : {&tracks.P_rect_00, &tracks.P_rect_01}) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) (*P)(r, c) = in.f64();
    }
  }
  if (!tracks.P_rect_00.allFinite() || !tracks.P_rect_01.allFinite()) {
    throw IoError(path + ": non-finite projection matrix in the header");
  }
  const std::uint32_t frames = in.u32();
  if (frames > in.remaining() / 4) throw IoError(path + ": truncated track file");
  tracks.frames.resize(frames);
  for (std::uint32_t k = 0; k < frames; ++k) {
    const std::uint32_t count = in.u32();
    if (count > in.remaining() / kObservationBytes) throw IoError(path + ": truncated track file");
    TrackedFrame& frame = tracks.frames[k];
    frame.resize(count);
    for (StereoObservation& o : frame) {
      o.track_id = in.u32();
      for (float* value : {&o.u_left_px, &o.v_left_px, &o.u_right_px, &o.v_right_px}) {
        *value = in.f32();
        if (!std::isfinite(*value)) {
          throw IoError(path + ": non-finite coordinate in frame " + std::to_string(k));
        }
      }
    }
    try {
      checkIdsIncrease(frame, k, path);
    } catch (const InvalidInputError& e) {
      throw IoError(e.what());
    }
  }
  if (in.remaining() != 0) throw IoError(path + ": " + std::to_string(in.remaining()) + " bytes after the last frame");
  return tracks;
}

}  // namespace oneshot_calib::core
