// Microbenchmarks of the span loop: each t_w model alone (fill), and fill plus Phong shading of
// the span (span), for spans of several lengths and h. Items are pixels: the reported rate is
// pixels per second; ns per pixel is its inverse. Run: build/bench/pcphong_bench.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/lighting.h"
#include "cpu/models/tw_model.h"
#include "cpu/shade.h"
#include "cpu/shade_wide.h"

namespace pcphong {
namespace {

// Every model `--models all` names.
const std::vector<std::string>& bench_models() {
  static const std::vector<std::string> m = model_names();
  return m;
}

SpanParams span(int length, double h) {
  SpanParams s;
  s.count = length;
  s.offset0 = 0.5f;
  s.inv_length = 1.0f / float(length);
  s.oow_a = 1.0f;
  s.oow_b = float(1.0 / h);
  return s;
}

void BM_Fill(benchmark::State& state) {
  const auto model = make_model(bench_models()[std::size_t(state.range(0))]);
  const int length = int(state.range(1));
  const double h = double(state.range(2)) / 10.0;
  const SpanParams s = span(length, h);
  std::vector<float> tw(static_cast<std::size_t>(length));
  for (auto _ : state) {
    model->fill(s, tw.data());
    benchmark::DoNotOptimize(tw.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * length);
  state.SetLabel(model->name() + " L=" + std::to_string(length) + " h=" + std::to_string(h).substr(0, 4));
}

void BM_Span(benchmark::State& state) {
  const auto model = make_model(bench_models()[std::size_t(state.range(0))]);
  const int length = int(state.range(1));
  const double h = double(state.range(2)) / 10.0;
  const SpanParams s = span(length, h);
  Material mat;
  mat.base_color = {0.8f, 0.6f, 0.4f};
  mat.metallic = 0.2f;
  mat.roughness = 0.4f;
  const PhongMaterial pm = phong_material(mat);
  std::vector<EyeLight> lights = {default_light()};
  EyeLight point;
  point.type = 1;
  point.position = glm::vec3(1, 2, -3);
  point.color = glm::vec3(8.0f);
  lights.push_back(point);
  ShadeStaging staging;
  set_wide_kernels(staging, WideDraw{});  // varyings from t_w, read from the array the model fills
  const ShadeContext ctx{&pm, &lights, false, false, VaryingPlanes::None, InlineTw::None, &staging};
  SpanEnd a, b;
  a.x = 0;
  b.x = float(length);
  a.oow = s.oow_a;
  b.oow = s.oow_b;
  a.z = 0.2f;
  b.z = 0.9f;
  a.normal = glm::normalize(glm::vec3(-0.5f, 0.6f, 0.6f));
  b.normal = glm::normalize(glm::vec3(0.6f, 0.5f, 0.6f));
  a.position = glm::vec3(-1, 0, -2);
  b.position = glm::vec3(1, 0, -2.0f * float(h));
  SetupTriangle tri;  // its depth plane: 0.2 at the left end, 0.9 at the right, as a and b
  tri.z = {0.2f, 0.7f / float(length), 0.0f};
  Image frame(length, 1);
  std::vector<float> tw(static_cast<std::size_t>(length));
  for (auto _ : state) {
    std::fill(frame.depth.begin(), frame.depth.end(), 1.0f);
    model->fill(s, tw.data());
    shade_span(ctx, tri, a, b, s, nullptr, tw.data(), 0, 0, 0.0f, frame);
    shade_flush(staging, frame);
    benchmark::DoNotOptimize(frame.rgba.data());
  }
  state.SetItemsProcessed(state.iterations() * length);
  state.SetLabel(model->name() + " L=" + std::to_string(length) + " h=" + std::to_string(h).substr(0, 4));
}

void Args(benchmark::internal::Benchmark* b) {
  for (int m = 0; m < int(bench_models().size()); ++m)
    for (int length : {16, 64, 256, 1024})
      for (int h10 : {15, 30, 100}) b->Args({m, length, h10});
}

BENCHMARK(BM_Fill)->Apply(Args);
BENCHMARK(BM_Span)->Apply(Args);

}  // namespace
}  // namespace pcphong

BENCHMARK_MAIN();
