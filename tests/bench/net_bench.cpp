// engine/net: decoding 384-double skin frames (an iCub *_comp port's message: index, the
// PortCommand with a Stamp envelope, the Vector header, 3072 bytes of doubles), as the reader
// thread does: frame decoder -> message -> the number-vector fast path. The reference in the
// same binary is a memcpy of the same bytes (what touching the frame once costs); the generic
// Bottle decoder (a Value per double) is shown for comparison. Target: >= 100k frames/s.
#include <benchmark/benchmark.h>

#include <cstring>
#include <vector>

#include "net/bottle.h"
#include "net/wire.h"

namespace {

using namespace periskin::net;

std::string skin_frame(int seq) {
  std::vector<double> v(384);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = seq + 0.25 * static_cast<double>(i);
  return encode_vector_message(v, PortCommand::data(stamp_envelope(seq, 1797090312.49592 + 0.02 * seq)));
}

void BM_MemcpyReference(benchmark::State& state) {
  const std::string frame = skin_frame(138);
  std::vector<char> out(frame.size());
  for (auto _ : state) {
    std::memcpy(out.data(), frame.data(), frame.size());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(frame.size()));
}
BENCHMARK(BM_MemcpyReference);

void BM_DecodeSkinFrame(benchmark::State& state) {
  const std::string frame = skin_frame(138);
  WireDecoder d(WireDecoder::Role::Connecting);
  d.feed(encode_header_reply(10003));
  d.next();
  std::vector<double> values;
  for (auto _ : state) {
    d.feed(frame);
    auto e = d.next();
    const auto& c = e->content;
    const bool ok = decode_number_vector(std::span(reinterpret_cast<const std::uint8_t*>(c.data()), c.size()), values);
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(values.data());
  }
  if (values.size() != 384 || values[383] != 138 + 0.25 * 383) state.SkipWithError("wrong decode");
  state.SetItemsProcessed(state.iterations());
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(frame.size()));
}
BENCHMARK(BM_DecodeSkinFrame);

void BM_DecodeSkinFrameGenericBottle(benchmark::State& state) {
  const std::string frame = skin_frame(138);
  WireDecoder d(WireDecoder::Role::Connecting);
  d.feed(encode_header_reply(10003));
  d.next();
  for (auto _ : state) {
    d.feed(frame);
    auto e = d.next();
    Bottle b = decode_binary(e->content);
    benchmark::DoNotOptimize(b.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DecodeSkinFrameGenericBottle);

}  // namespace

BENCHMARK_MAIN();
