#include "export/Mp4Writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <cmath>
#include <cstring>
#include <mutex>

#include "core/Error.h"

namespace diaphane::exporting {
namespace {

std::string avError(int code) {
    char buf[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, buf, sizeof buf);
    return buf;
}

}  // namespace

// Everything FFmpeg, freed in reverse order of creation.
struct Mp4Writer::Codec {
    AVFormatContext* format = nullptr;
    AVCodecContext* encoder = nullptr;
    AVStream* stream = nullptr;
    SwsContext* scale = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    bool ioOpen = false;
    bool headerWritten = false;
    std::int64_t nextPts = 0;

    ~Codec() {
        av_packet_free(&packet);
        av_frame_free(&frame);
        sws_freeContext(scale);
        avcodec_free_context(&encoder);
        if (format && ioOpen) avio_closep(&format->pb);
        avformat_free_context(format);
    }
};

int Mp4Writer::evenSize(int requested) { return std::max(2, requested & ~1); }

Mp4Writer::Mp4Writer(const std::string& path, const Mp4Options& options) : path_(path) {
    // FFmpeg's log is process-wide and prints x264's banner and settings at its default level
    // (info) to stderr; keep warnings and errors. A level the program chose stays.
    static std::once_flag quiet;
    std::call_once(quiet, [] {
        if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_WARNING);
    });
    if (options.width < 2 || options.height < 2) throw Error(path, "the movie is too small");
    if (!(options.fps > 0.0) || options.fps > 1000.0) {
        throw Error(path, "the frame rate must be in (0, 1000] frames per second");
    }
    file_ = std::make_unique<AtomicFile>(path);
    codec_ = std::make_unique<Codec>();
    Codec& c = *codec_;
    auto fail = [&](const std::string& what, int code) {
        throw Error(path, what + (code ? ": " + avError(code) : std::string()));
    };

    int rc =
        avformat_alloc_output_context2(&c.format, nullptr, "mp4", file_->temporaryPath().c_str());
    if (rc < 0 || !c.format) fail("cannot set up an MP4 file", rc);
    const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
    if (!h264) h264 = avcodec_find_encoder(AV_CODEC_ID_H264);
    if (!h264) fail("this FFmpeg has no H.264 encoder (libx264)", 0);
    c.stream = avformat_new_stream(c.format, nullptr);
    c.encoder = avcodec_alloc_context3(h264);
    if (!c.stream || !c.encoder) fail("out of memory setting up the encoder", 0);

    const AVRational rate = av_d2q(options.fps, 100000);
    c.encoder->width = evenSize(options.width);
    c.encoder->height = evenSize(options.height);
    c.encoder->pix_fmt = AV_PIX_FMT_YUV420P;
    c.encoder->time_base = av_inv_q(rate);
    c.encoder->framerate = rate;
    c.encoder->gop_size = std::max(1, int(std::lround(options.fps)));
    c.encoder->color_range = AVCOL_RANGE_MPEG;
    c.encoder->colorspace = AVCOL_SPC_BT709;
    c.encoder->color_primaries = AVCOL_PRI_BT709;
    c.encoder->color_trc = AVCOL_TRC_IEC61966_2_1;
    if (c.format->oformat->flags & AVFMT_GLOBALHEADER) {
        c.encoder->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    }
    AVDictionary* opts = nullptr;
    av_dict_set(&opts, "preset", "medium", 0);
    av_dict_set(&opts, "crf", std::to_string(options.crf).c_str(), 0);
    rc = avcodec_open2(c.encoder, h264, &opts);
    av_dict_free(&opts);
    if (rc < 0) fail("cannot open the H.264 encoder", rc);
    rc = avcodec_parameters_from_context(c.stream->codecpar, c.encoder);
    if (rc < 0) fail("cannot set the stream parameters", rc);
    c.stream->time_base = c.encoder->time_base;
    c.stream->avg_frame_rate = rate;

    rc = avio_open(&c.format->pb, file_->temporaryPath().c_str(), AVIO_FLAG_WRITE);
    if (rc < 0) fail("cannot open for writing", rc);
    c.ioOpen = true;
    rc = avformat_write_header(c.format, nullptr);
    if (rc < 0) fail("cannot write the MP4 header", rc);
    c.headerWritten = true;

    c.frame = av_frame_alloc();
    c.packet = av_packet_alloc();
    if (!c.frame || !c.packet) fail("out of memory", 0);
    c.frame->format = c.encoder->pix_fmt;
    c.frame->width = c.encoder->width;
    c.frame->height = c.encoder->height;
    c.frame->color_range = c.encoder->color_range;
    c.frame->colorspace = c.encoder->colorspace;
    rc = av_frame_get_buffer(c.frame, 0);
    if (rc < 0) fail("out of memory for a frame", rc);

    c.scale = sws_getContext(c.encoder->width, c.encoder->height, AV_PIX_FMT_RGBA, c.encoder->width,
                             c.encoder->height, AV_PIX_FMT_YUV420P,
                             SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, nullptr, nullptr,
                             nullptr);
    if (!c.scale) fail("cannot set up the colour conversion", 0);
    // Full-range RGB in, BT.709 limited-range YUV out, as the stream is tagged.
    sws_setColorspaceDetails(c.scale, sws_getCoefficients(SWS_CS_ITU709), 1,
                             sws_getCoefficients(SWS_CS_ITU709), 0, 0, 1 << 16, 1 << 16);
}

Mp4Writer::~Mp4Writer() = default;  // an unfinished movie: Codec closes, AtomicFile deletes

int Mp4Writer::width() const { return codec_->encoder->width; }
int Mp4Writer::height() const { return codec_->encoder->height; }

namespace {

// Sends a frame (or, with null, the end of the stream) and writes every packet that is ready.
void encode(AVCodecContext* enc, AVFormatContext* fmt, AVStream* stream, AVFrame* frame,
            AVPacket* packet, const std::string& path) {
    int rc = avcodec_send_frame(enc, frame);
    if (rc < 0) throw Error(path, "the encoder refused a frame: " + avError(rc));
    for (;;) {
        rc = avcodec_receive_packet(enc, packet);
        if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
        if (rc < 0) throw Error(path, "encoding failed: " + avError(rc));
        av_packet_rescale_ts(packet, enc->time_base, stream->time_base);
        packet->stream_index = stream->index;
        rc = av_interleaved_write_frame(fmt, packet);
        if (rc < 0) throw Error(path, "cannot write: " + avError(rc));
    }
}

}  // namespace

void Mp4Writer::write(const Rgba8Image& image) {
    Codec& c = *codec_;
    if (!c.headerWritten) throw Error(path_, "the movie is already finished");
    if (image.width < c.encoder->width || image.height < c.encoder->height ||
        image.rgba.size() != std::size_t(image.width) * image.height * 4) {
        throw Error(path_, "a frame has the wrong size");
    }
    int rc = av_frame_make_writable(c.frame);
    if (rc < 0) throw Error(path_, "out of memory for a frame: " + avError(rc));
    // An odd-sized frame loses its last column or row (the encoder's size is even).
    const std::uint8_t* src[1] = {image.rgba.data()};
    const int srcStride[1] = {4 * image.width};
    sws_scale(c.scale, src, srcStride, 0, c.encoder->height, c.frame->data, c.frame->linesize);
    c.frame->pts = c.nextPts++;
    encode(c.encoder, c.format, c.stream, c.frame, c.packet, path_);
}

void Mp4Writer::finish() {
    Codec& c = *codec_;
    if (!c.headerWritten) throw Error(path_, "the movie is already finished");
    encode(c.encoder, c.format, c.stream, nullptr, c.packet, path_);
    const int rc = av_write_trailer(c.format);
    c.headerWritten = false;
    if (rc < 0) throw Error(path_, "cannot finish the MP4 file: " + avError(rc));
    avio_closep(&c.format->pb);
    c.ioOpen = false;
    file_->commit();
}

}  // namespace diaphane::exporting
