#include "Mp4Probe.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include <stdexcept>

namespace diaphane::test {
namespace {

struct Handles {
    AVFormatContext* format = nullptr;
    AVCodecContext* decoder = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    SwsContext* scale = nullptr;
    ~Handles() {
        sws_freeContext(scale);
        av_packet_free(&packet);
        av_frame_free(&frame);
        avcodec_free_context(&decoder);
        avformat_close_input(&format);
    }
};

void check(int rc, const char* what) {
    if (rc < 0) throw std::runtime_error(std::string(what) + " failed");
}

}  // namespace

DecodedMovie decodeMovie(const std::string& path, int keepFrames) {
    Handles h;
    check(avformat_open_input(&h.format, path.c_str(), nullptr, nullptr), "avformat_open_input");
    check(avformat_find_stream_info(h.format, nullptr), "avformat_find_stream_info");
    const int index = av_find_best_stream(h.format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    check(index, "av_find_best_stream");
    AVStream* stream = h.format->streams[index];
    const AVCodec* codec = avcodec_find_decoder(stream->codecpar->codec_id);
    if (!codec) throw std::runtime_error("no decoder");
    h.decoder = avcodec_alloc_context3(codec);
    check(avcodec_parameters_to_context(h.decoder, stream->codecpar), "parameters_to_context");
    check(avcodec_open2(h.decoder, codec, nullptr), "avcodec_open2");

    DecodedMovie m;
    m.codec = codec->name;
    const char* pf = av_get_pix_fmt_name(AVPixelFormat(stream->codecpar->format));
    m.pixelFormat = pf ? pf : "";
    m.width = stream->codecpar->width;
    m.height = stream->codecpar->height;
    m.rateNum = stream->avg_frame_rate.num;
    m.rateDen = stream->avg_frame_rate.den;

    h.frame = av_frame_alloc();
    h.packet = av_packet_alloc();
    auto take = [&] {
        for (;;) {
            const int rc = avcodec_receive_frame(h.decoder, h.frame);
            if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
            check(rc, "avcodec_receive_frame");
            if (int(m.decoded.size()) < keepFrames) {
                // The exporter's conversion, inverted: BT.709 limited-range YUV to full RGB.
                h.scale = sws_getCachedContext(
                    h.scale, h.frame->width, h.frame->height, AVPixelFormat(h.frame->format),
                    h.frame->width, h.frame->height, AV_PIX_FMT_RGBA,
                    SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, nullptr, nullptr, nullptr);
                sws_setColorspaceDetails(h.scale, sws_getCoefficients(SWS_CS_ITU709), 0,
                                         sws_getCoefficients(SWS_CS_ITU709), 1, 0, 1 << 16,
                                         1 << 16);
                Rgba8Image img;
                img.width = h.frame->width;
                img.height = h.frame->height;
                img.rgba.resize(std::size_t(img.width) * img.height * 4);
                std::uint8_t* dst[1] = {img.rgba.data()};
                const int stride[1] = {4 * img.width};
                sws_scale(h.scale, h.frame->data, h.frame->linesize, 0, h.frame->height, dst,
                          stride);
                m.decoded.push_back(std::move(img));
            }
            ++m.frames;
        }
    };
    while (av_read_frame(h.format, h.packet) >= 0) {
        if (h.packet->stream_index == index) {
            check(avcodec_send_packet(h.decoder, h.packet), "avcodec_send_packet");
            take();
        }
        av_packet_unref(h.packet);
    }
    check(avcodec_send_packet(h.decoder, nullptr), "flush");
    take();
    return m;
}

}  // namespace diaphane::test
