// The FFmpeg module behind io/video_file.hpp (opened when a video is asked
// for). Its contract (ABI version, entry points) is io/video_module_abi.hpp.
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/video_module_abi.hpp"

namespace {

std::string avError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

struct Video {
  AVFormatContext* format = nullptr;
  AVCodecContext* encoder = nullptr;
  AVStream* stream = nullptr;
  SwsContext* scaler = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  int width = 0, height = 0;         // the picture's
  int codedW = 0, codedH = 0;        // the encoder's (even for 4:2:0)
  std::vector<std::uint8_t> padded;  // the picture with its last column and row repeated to the coded size
  std::int64_t next = 0;

  ~Video() {
    sws_freeContext(scaler);
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&encoder);
    if (format) {
      if (format->pb) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }

  // Sends `f` (null: flush) and writes every packet the encoder gives back.
  int encode(const AVFrame* f, std::string* error) {
    int r = avcodec_send_frame(encoder, f);
    if (r < 0) {
      *error = "cannot encode a frame (" + avError(r) + ")";
      return silimp::kExitFailure;
    }
    while ((r = avcodec_receive_packet(encoder, packet)) >= 0) {
      av_packet_rescale_ts(packet, encoder->time_base, stream->time_base);
      packet->stream_index = stream->index;
      r = av_interleaved_write_frame(format, packet);
      if (r < 0) {
        *error = "cannot write a frame (" + avError(r) + ")";
        return silimp::kExitFailure;
      }
    }
    if (r != AVERROR(EAGAIN) && r != AVERROR_EOF) {
      *error = "cannot encode a frame (" + avError(r) + ")";
      return silimp::kExitFailure;
    }
    return silimp::kExitOk;
  }
};

const AVCodec* encoderFor(const std::string& container) {
  if (container == "mp4") {
    if (const AVCodec* c = avcodec_find_encoder_by_name("libx264")) return c;
    return avcodec_find_encoder(AV_CODEC_ID_H264);
  }
  if (container == "webm") {
    if (const AVCodec* c = avcodec_find_encoder_by_name("libvpx-vp9")) return c;
    return avcodec_find_encoder(AV_CODEC_ID_VP9);
  }
  if (container == "gif") return avcodec_find_encoder(AV_CODEC_ID_GIF);
  if (container == "webp") return avcodec_find_encoder_by_name("libwebp_anim");
  return nullptr;
}

}  // namespace

int silimp_module_abi_version() { return silimp::kVideoModuleAbi.version; }

int silimp_video_open(const char* path, const char* container, int w, int h, double fps, int quality, int colour,
                      void** out, std::string* error) {
  *out = nullptr;
  av_log_set_level(AV_LOG_ERROR);  // the encoders' statistics are not for the user
  try {
    auto v = std::make_unique<Video>();
    const std::string kind = container;
    const bool gif = kind == "gif", webp = kind == "webp";
    v->width = w;
    v->height = h;
    v->codedW = gif || webp ? w : w + (w & 1);  // H.264 and VP9 in 4:2:0 want even sizes
    v->codedH = gif || webp ? h : h + (h & 1);
    int r = avformat_alloc_output_context2(&v->format, nullptr, container, path);
    if (r < 0 || !v->format) {
      *error = "no " + kind + " container in this FFmpeg (" + avError(r) + ")";
      return silimp::kExitFailure;
    }
    const AVCodec* codec = encoderFor(kind);
    if (!codec) {
      *error = "no " + kind + " encoder in this FFmpeg";
      return silimp::kExitFailure;
    }
    v->encoder = avcodec_alloc_context3(codec);
    v->packet = av_packet_alloc();
    v->frame = av_frame_alloc();
    if (!v->encoder || !v->packet || !v->frame) {
      *error = "out of memory";
      return silimp::kExitFailure;
    }
    const AVRational rate = av_d2q(fps, 1000000);
    AVCodecContext* e = v->encoder;
    e->width = v->codedW;
    e->height = v->codedH;
    e->time_base = av_inv_q(rate);
    e->framerate = rate;
    e->pix_fmt = gif ? (colour ? AV_PIX_FMT_RGB8 : AV_PIX_FMT_GRAY8) : AV_PIX_FMT_YUV420P;
    e->gop_size = 60;
    // The same file for the same frames: no dates or random IDs in it, and
    // encoder threads fixed (libvpx's output follows their count). x264's
    // output still varies from run to run (docs/animation.md).
    e->flags |= AV_CODEC_FLAG_BITEXACT;
    e->thread_count = 2;
    v->format->flags |= AVFMT_FLAG_BITEXACT;
    const double q = std::clamp(quality, 0, 100) / 100.0;
    if (kind == "mp4") {
      av_opt_set(e->priv_data, "preset", "fast", 0);
      av_opt_set(e->priv_data, "tune", "animation", 0);
      av_opt_set_double(e->priv_data, "crf", 51.0 - 41.0 * q, 0);  // 100: 10, 75: 20, 0: 51
    } else if (kind == "webm") {
      av_opt_set_int(e->priv_data, "crf", std::lround(63.0 - 53.0 * q), 0);  // 100: 10, 75: 23, 0: 63
      av_opt_set_int(e->priv_data, "b", 0, 0);
      av_opt_set(e->priv_data, "deadline", "good", 0);
      av_opt_set_int(e->priv_data, "cpu-used", 4, 0);
      av_opt_set_int(e->priv_data, "row-mt", 1, 0);
    }
    if (webp) {
      av_opt_set_double(e->priv_data, "quality", 100.0 * q, 0);
      av_opt_set_int(e->priv_data, "compression_level", 4, 0);
    }
    if (v->format->oformat->flags & AVFMT_GLOBALHEADER) e->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    if ((r = avcodec_open2(e, codec, nullptr)) < 0) {
      *error = std::string("cannot open the ") + codec->name + " encoder (" + avError(r) + ")";
      return silimp::kExitFailure;
    }
    v->stream = avformat_new_stream(v->format, nullptr);
    if (!v->stream || avcodec_parameters_from_context(v->stream->codecpar, e) < 0) {
      *error = "cannot make the video stream";
      return silimp::kExitFailure;
    }
    v->stream->time_base = e->time_base;
    v->stream->avg_frame_rate = rate;
    v->frame->format = e->pix_fmt;
    v->frame->width = e->width;
    v->frame->height = e->height;
    if ((r = av_frame_get_buffer(v->frame, 0)) < 0) {
      *error = "out of memory (" + avError(r) + ")";
      return silimp::kExitFailure;
    }
    v->scaler = sws_getContext(v->codedW, v->codedH, AV_PIX_FMT_RGB24, v->codedW, v->codedH, e->pix_fmt,
                               SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, nullptr, nullptr, nullptr);
    if (!v->scaler) {
      *error = "cannot convert RGB to the encoder's pixels";
      return silimp::kExitFailure;
    }
    if ((r = avio_open(&v->format->pb, path, AVIO_FLAG_WRITE)) < 0) {
      *error = "cannot open for writing (" + avError(r) + ")";
      return silimp::kExitBadInput;
    }
    AVDictionary* muxing = nullptr;
    if (gif || webp) av_dict_set(&muxing, "loop", "0", 0);  // play forever
    r = avformat_write_header(v->format, &muxing);
    av_dict_free(&muxing);
    if (r < 0) {
      *error = "cannot write the header (" + avError(r) + ")";
      return silimp::kExitFailure;
    }
    v->padded.resize(static_cast<std::size_t>(v->codedW) * v->codedH * 3);
    *out = v.release();
    return silimp::kExitOk;
  } catch (const std::exception& e) {
    *error = e.what();
    return silimp::kExitFailure;
  }
}

int silimp_video_frame(void* video, const std::uint8_t* rgb, std::string* error) {
  try {
    Video& v = *static_cast<Video*>(video);
    const std::size_t row = static_cast<std::size_t>(v.width) * 3, coded = static_cast<std::size_t>(v.codedW) * 3;
    for (int y = 0; y < v.codedH; ++y) {
      std::uint8_t* dst = v.padded.data() + y * coded;
      std::memcpy(dst, rgb + std::min(y, v.height - 1) * row, row);
      if (v.codedW > v.width) std::memcpy(dst + row, dst + row - 3, 3);
    }
    int r = av_frame_make_writable(v.frame);
    if (r < 0) {
      *error = "out of memory (" + avError(r) + ")";
      return silimp::kExitFailure;
    }
    const std::uint8_t* src[1] = {v.padded.data()};
    const int stride[1] = {static_cast<int>(coded)};
    sws_scale(v.scaler, src, stride, 0, v.codedH, v.frame->data, v.frame->linesize);
    v.frame->pts = v.next++;
    return v.encode(v.frame, error);
  } catch (const std::exception& e) {
    *error = e.what();
    return silimp::kExitFailure;
  }
}

int silimp_video_close(void* video, int finish, std::string* error) {
  std::unique_ptr<Video> v(static_cast<Video*>(video));
  if (!finish) return silimp::kExitOk;
  try {
    if (const int s = v->encode(nullptr, error); s != silimp::kExitOk) return s;
    if (const int r = av_write_trailer(v->format); r < 0) {
      *error = "cannot finish the file (" + avError(r) + ")";
      return silimp::kExitFailure;
    }
    if (const int r = avio_closep(&v->format->pb); r < 0) {
      *error = "cannot close the file (" + avError(r) + ")";
      return silimp::kExitFailure;
    }
    return silimp::kExitOk;
  } catch (const std::exception& e) {
    *error = e.what();
    return silimp::kExitFailure;
  }
}
