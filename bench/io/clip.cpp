#include "bench/io/clip.h"

#include <algorithm>
#include <cstring>
#include <mutex>
#include <stdexcept>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace pegaso::io {
namespace {

// libavformat's I/O buffer size (bytes).
constexpr int kIoBuffer = 1 << 16;

std::runtime_error clipError(const std::string& what, int code = 0) {
  std::string text = "clip: " + what;
  if (code < 0) {
    char buf[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, buf, sizeof buf);
    text += ": " + std::string(buf);
  }
  return std::runtime_error(text);
}

// FFmpeg's libraries log to stderr; every failure here is an exception.
void quiet() {
  static std::once_flag once;
  std::call_once(once, [] { av_log_set_level(AV_LOG_QUIET); });
}

int check(int code, const std::string& what) {
  if (code < 0) throw clipError(what, code);
  return code;
}

// A file in memory behind libavformat's custom I/O: written at a position
// that seeking moves (the muxer goes back to write the duration), or read.
struct MemoryFile {
  std::string bytes;
  int64_t pos = 0;

  static int read(void* self, uint8_t* buf, int n) {
    auto* f = static_cast<MemoryFile*>(self);
    const int64_t left = static_cast<int64_t>(f->bytes.size()) - f->pos;
    if (left <= 0) return AVERROR_EOF;
    const int k = static_cast<int>(std::min<int64_t>(n, left));
    std::memcpy(buf, f->bytes.data() + f->pos, k);
    f->pos += k;
    return k;
  }
  // FFmpeg 5.1's callback takes a non-const buffer.
  static int write(void* self, uint8_t* buf, int n) {
    auto* f = static_cast<MemoryFile*>(self);
    const size_t end = static_cast<size_t>(f->pos) + n;
    if (end > f->bytes.size()) f->bytes.resize(end);
    std::memcpy(f->bytes.data() + f->pos, buf, n);
    f->pos = static_cast<int64_t>(end);
    return n;
  }
  static int64_t seek(void* self, int64_t offset, int whence) {
    auto* f = static_cast<MemoryFile*>(self);
    const int64_t size = static_cast<int64_t>(f->bytes.size());
    if (whence & AVSEEK_SIZE) return size;
    int64_t to = offset;
    if ((whence & 3) == SEEK_CUR) to += f->pos;
    if ((whence & 3) == SEEK_END) to += size;
    if (to < 0) return AVERROR(EINVAL);
    f->pos = to;
    return to;
  }
};

// A custom AVIOContext over a MemoryFile (freed with its buffer).
AVIOContext* memoryIo(MemoryFile& f, bool writing) {
  auto* buffer = static_cast<unsigned char*>(av_malloc(kIoBuffer));
  if (!buffer) throw clipError("out of memory");
  AVIOContext* io = avio_alloc_context(buffer, kIoBuffer, writing ? 1 : 0, &f,
                                       writing ? nullptr : &MemoryFile::read,
                                       writing ? &MemoryFile::write : nullptr, &MemoryFile::seek);
  if (!io) {
    av_free(buffer);
    throw clipError("out of memory");
  }
  return io;
}

void freeIo(AVIOContext*& io) {
  if (!io) return;
  av_freep(&io->buffer);
  avio_context_free(&io);
}

// What encoding or decoding holds, freed in reverse.
struct Codec {
  explicit Codec(bool reading) : reading(reading) {}
  bool reading;
  MemoryFile file;
  AVIOContext* io = nullptr;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  ~Codec() {
    sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (reading)
      avformat_close_input(&format);
    else if (format)
      avformat_free_context(format);
    freeIo(io);
  }
};

}  // namespace

struct ClipEncoder::Impl : Codec {
  Impl() : Codec(false) {}
  int width = 0, height = 0;
  AVStream* stream = nullptr;
  int frames = 0;
  bool finished = false;

  // Every packet the encoder has ready, to the muxer.
  void drain() {
    while (true) {
      const int r = avcodec_receive_packet(codec, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      check(r, "encoding a frame");
      if (packet->duration == 0) packet->duration = 1;
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(format, packet), "writing a frame");
    }
  }
};

ClipEncoder::ClipEncoder(int width, int height, int64_t frame_us)
    : impl_(std::make_unique<Impl>()) {
  if (width <= 0 || height <= 0 || width % 2 || height % 2)
    throw clipError("frames must have an even width and height, not " + std::to_string(width) +
                    "x" + std::to_string(height));
  if (frame_us <= 0) throw clipError("a frame must last a positive time");
  quiet();
  Impl& m = *impl_;
  m.width = width;
  m.height = height;
  const AVCodec* vp9 = avcodec_find_encoder_by_name("libvpx-vp9");
  if (!vp9) throw clipError("libavcodec has no libvpx-vp9 encoder");
  check(avformat_alloc_output_context2(&m.format, nullptr, "webm", nullptr), "the WebM muxer");
  m.io = memoryIo(m.file, true);
  m.format->pb = m.io;
  m.format->flags |= AVFMT_FLAG_CUSTOM_IO | AVFMT_FLAG_BITEXACT;
  m.codec = avcodec_alloc_context3(vp9);
  if (!m.codec) throw clipError("out of memory");
  m.codec->width = width;
  m.codec->height = height;
  m.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  av_reduce(&m.codec->time_base.num, &m.codec->time_base.den, frame_us, 1000000, 1 << 30);
  m.codec->framerate = av_inv_q(m.codec->time_base);
  // A key frame every 25 frames, so that a player seeks quickly; one thread,
  // so that the same frames give the same bytes; constant quality.
  m.codec->gop_size = 25;
  m.codec->thread_count = 1;
  m.codec->bit_rate = 0;
  m.codec->flags |= AV_CODEC_FLAG_BITEXACT;
  av_opt_set(m.codec->priv_data, "deadline", "realtime", 0);
  av_opt_set_int(m.codec->priv_data, "cpu-used", 8, 0);
  av_opt_set_int(m.codec->priv_data, "crf", 30, 0);
  av_opt_set_int(m.codec->priv_data, "lag-in-frames", 0, 0);
  check(avcodec_open2(m.codec, vp9, nullptr), "opening the VP9 encoder");
  m.stream = avformat_new_stream(m.format, nullptr);
  if (!m.stream) throw clipError("out of memory");
  m.stream->time_base = m.codec->time_base;
  check(avcodec_parameters_from_context(m.stream->codecpar, m.codec), "the stream's parameters");
  check(avformat_write_header(m.format, nullptr), "writing the WebM header");
  m.frame = av_frame_alloc();
  m.packet = av_packet_alloc();
  if (!m.frame || !m.packet) throw clipError("out of memory");
  m.frame->format = AV_PIX_FMT_YUV420P;
  m.frame->width = width;
  m.frame->height = height;
  check(av_frame_get_buffer(m.frame, 0), "a frame buffer");
  m.sws = sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P,
                         SWS_BILINEAR | SWS_ACCURATE_RND | SWS_BITEXACT, nullptr, nullptr, nullptr);
  if (!m.sws) throw clipError("no RGB to YUV conversion");
}

ClipEncoder::~ClipEncoder() = default;

int ClipEncoder::frames() const { return impl_->frames; }
int ClipEncoder::width() const { return impl_->width; }
int ClipEncoder::height() const { return impl_->height; }

void ClipEncoder::add(const uint8_t* rgb) {
  Impl& m = *impl_;
  if (m.finished) throw clipError("a frame added to a finished clip");
  check(av_frame_make_writable(m.frame), "a frame buffer");
  const uint8_t* src[1] = {rgb};
  const int stride[1] = {3 * m.width};
  sws_scale(m.sws, src, stride, 0, m.height, m.frame->data, m.frame->linesize);
  m.frame->pts = m.frames++;
  check(avcodec_send_frame(m.codec, m.frame), "encoding a frame");
  m.drain();
}

std::string ClipEncoder::finish() {
  Impl& m = *impl_;
  if (m.finished) throw clipError("a clip finished twice");
  m.finished = true;
  check(avcodec_send_frame(m.codec, nullptr), "flushing the encoder");
  m.drain();
  check(av_write_trailer(m.format), "writing the WebM trailer");
  avio_flush(m.io);
  return std::move(m.file.bytes);
}

namespace {

void takeFrames(Codec& d, const AVStream* s, DecodedClip& out) {
  while (true) {
    const int r = avcodec_receive_frame(d.codec, d.frame);
    if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
    check(r, "decoding a frame");
    std::vector<uint8_t> rgb(3 * static_cast<size_t>(out.width) * out.height);
    uint8_t* dst[1] = {rgb.data()};
    const int stride[1] = {3 * out.width};
    sws_scale(d.sws, d.frame->data, d.frame->linesize, 0, out.height, dst, stride);
    out.rgb.push_back(std::move(rgb));
    out.times.push_back(static_cast<double>(d.frame->best_effort_timestamp) * av_q2d(s->time_base));
  }
}

}  // namespace

DecodedClip decodeClip(const std::string& webm) {
  quiet();
  Codec d(true);
  d.file.bytes = webm;
  d.io = memoryIo(d.file, false);
  d.format = avformat_alloc_context();
  if (!d.format) throw clipError("out of memory");
  d.format->pb = d.io;
  d.format->flags |= AVFMT_FLAG_CUSTOM_IO;
  if (const int r = avformat_open_input(&d.format, nullptr, av_find_input_format("webm"), nullptr);
      r < 0) {
    d.format = nullptr;  // freed by avformat_open_input
    throw clipError("not a WebM file", r);
  }
  check(avformat_find_stream_info(d.format, nullptr), "reading the streams");
  if (d.format->nb_streams != 1 || d.format->streams[0]->codecpar->codec_type != AVMEDIA_TYPE_VIDEO)
    throw clipError("expected one video stream");
  const AVStream* s = d.format->streams[0];
  const AVCodec* decoder = avcodec_find_decoder(s->codecpar->codec_id);
  if (!decoder) throw clipError("no decoder for the clip's codec");
  d.codec = avcodec_alloc_context3(decoder);
  if (!d.codec) throw clipError("out of memory");
  check(avcodec_parameters_to_context(d.codec, s->codecpar), "the stream's parameters");
  d.codec->thread_count = 1;
  check(avcodec_open2(d.codec, decoder, nullptr), "opening the decoder");
  DecodedClip out;
  out.width = d.codec->width;
  out.height = d.codec->height;
  out.duration = d.format->duration == AV_NOPTS_VALUE
                     ? 0
                     : static_cast<double>(d.format->duration) / AV_TIME_BASE;
  d.sws = sws_getContext(out.width, out.height, d.codec->pix_fmt, out.width, out.height,
                         AV_PIX_FMT_RGB24, SWS_BILINEAR | SWS_ACCURATE_RND | SWS_BITEXACT, nullptr,
                         nullptr, nullptr);
  d.frame = av_frame_alloc();
  d.packet = av_packet_alloc();
  if (!d.sws || !d.frame || !d.packet) throw clipError("out of memory");
  while (true) {
    const int r = av_read_frame(d.format, d.packet);
    if (r == AVERROR_EOF) break;
    check(r, "reading a frame");
    const int sent = avcodec_send_packet(d.codec, d.packet);
    av_packet_unref(d.packet);
    check(sent, "decoding a frame");
    takeFrames(d, s, out);
  }
  check(avcodec_send_packet(d.codec, nullptr), "flushing the decoder");
  takeFrames(d, s, out);
  return out;
}

}  // namespace pegaso::io
