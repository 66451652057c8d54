// Scene parsing and evaluation. Time per iteration = per parse or per frame (the evaluate cases
// report microseconds); items_per_second = groups parsed or nodes evaluated per second.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <benchmark/benchmark.h>
#include <tinyxml2.h>

#include <orrery/scene/frame.hpp>
#include <orrery/scene/plan.hpp>
#include <orrery/scene/scene.hpp>

namespace fs = std::filesystem;
using namespace orrery::scene;

namespace {

enum class Motion { none, timed_rotate, aligned_curve };

// A folder with the one model file every generated scene names (load_scene checks existence).
const fs::path& bench_dir() {
    static const fs::path dir = [] {
        fs::path d = fs::temp_directory_path() / "orrery-bench-scene";
        fs::create_directories(d);
        std::ofstream(d / "box.3d") << "";
        return d;
    }();
    return dir;
}

// `groups` groups below the top one: 100 children of the top group, the rest spread below them
// (depth 2), each with a transform and a model. 10 000 groups → 10 001 nodes.
std::string generate_scene(int groups, Motion motion) {
    std::string s = "<world>\n<window width=\"512\" height=\"512\"/>\n<camera>\n"
                    "<position x=\"10\" y=\"10\" z=\"10\"/><lookAt x=\"0\" y=\"0\" z=\"0\"/>\n"
                    "</camera>\n<group>\n";
    const int parents = groups < 100 ? groups : 100;
    const int per_parent = parents > 0 ? (groups - parents) / parents : 0;
    int made = 0;
    auto group_open = [&](int k) {
        ++made;
        s += "<group><transform>";
        switch (motion) {
        case Motion::none:
            s += "<rotate angle=\"" + std::to_string(k % 360) + "\" x=\"0\" y=\"1\" z=\"0\"/>";
            break;
        case Motion::timed_rotate:
            s += "<rotate time=\"" + std::to_string(1 + k % 17) + "\" x=\"0\" y=\"1\" z=\"0\"/>";
            break;
        case Motion::aligned_curve:
            s += "<translate time=\"" + std::to_string(2 + k % 13) +
                 "\" align=\"true\"><point x=\"0\" y=\"0\" z=\"4\"/><point x=\"4\" y=\"1\" "
                 "z=\"0\"/><point x=\"0\" y=\"0\" z=\"-4\"/><point x=\"-4\" y=\"2\" "
                 "z=\"0\"/></translate>";
            break;
        }
        s += "<translate x=\"1.5\" y=\"0\" z=\"0\"/><scale x=\"0.5\" y=\"0.5\" z=\"0.5\"/>"
             "</transform><models><model file=\"box.3d\"><color><diffuse R=\"10\" G=\"20\" "
             "B=\"30\"/></color></model></models>\n";
    };
    for (int p = 0; p < parents; ++p) {
        group_open(made);
        const int children = (p + 1 == parents) ? groups - made : per_parent;
        for (int c = 0; c < children && made < groups; ++c) {
            group_open(made);
            s += "</group>\n";
        }
        s += "</group>\n";
    }
    s += "</group>\n</world>\n";
    return s;
}

Scene make_scene(int groups, Motion motion) {
    LoadReport r = parse_scene(generate_scene(groups, motion), bench_dir() / "bench.xml");
    if (!r.ok()) {
        std::fprintf(stderr, "bench scene: %s\n", r.errors.front().describe().c_str());
        std::abort();
    }
    return std::move(*r.scene);
}

// Baseline: tinyxml2 alone on the same text (what any parser built on it must pay).
void BM_ParseXmlOnly(benchmark::State& state) {
    const std::string text = generate_scene(static_cast<int>(state.range(0)), Motion::none);
    for (auto _ : state) {
        tinyxml2::XMLDocument doc;
        doc.Parse(text.data(), text.size());
        benchmark::DoNotOptimize(doc.RootElement());
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
    state.counters["bytes"] = static_cast<double>(text.size());
}
BENCHMARK(BM_ParseXmlOnly)->Arg(10000)->Unit(benchmark::kMillisecond);

// The whole parse: XML, validation, the Scene value, path checks (one model file, checked once).
void BM_ParseScene(benchmark::State& state) {
    const std::string text = generate_scene(static_cast<int>(state.range(0)), Motion::none);
    const fs::path source = bench_dir() / "bench.xml";
    for (auto _ : state) {
        LoadReport r = parse_scene(text, source);
        benchmark::DoNotOptimize(r.scene->nodes.data());
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ParseScene)->Arg(10000)->Unit(benchmark::kMillisecond);

// The per-frame loop of a renderer: one Frame reused across iterations (evaluate_into), sized
// by a first call before timing, so the figures are the work per frame, not first-touch page
// faults (a fresh Frame for these scenes is about 2 MB: some 500 pages at ~10 us each here).
// `planned`: through an EvaluationPlan made once before the loop (what a render loop does);
// otherwise the plain evaluate_into(scene, t), which computes every matrix from the operations.
void evaluate_case(benchmark::State& state, Motion motion, bool curves, bool planned) {
    const Scene scene = make_scene(static_cast<int>(state.range(0)), motion);
    EvaluateOptions options;
    options.curves = curves;
    const EvaluationPlan plan(scene, options);
    Frame frame;
    const auto evaluate_at = [&](double t) {
        if (planned) {
            evaluate_into(scene, plan, t, frame, options);
        } else {
            evaluate_into(scene, t, frame, options);
        }
    };
    evaluate_at(0.0); // size the buffers once
    double t = 0.0;
    for (auto _ : state) {
        t += 1.0 / 60.0;
        evaluate_at(t);
        benchmark::DoNotOptimize(frame.draws.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(scene.nodes.size()));
    state.counters["nodes"] = static_cast<double>(scene.nodes.size());
    state.counters["curve_points"] = static_cast<double>(frame.curve_points.size());
}

// Baseline: static transforms only (three matrices per node, no time dependence).
void BM_EvaluateStatic(benchmark::State& state) {
    evaluate_case(state, Motion::none, false, false);
}
BENCHMARK(BM_EvaluateStatic)->Arg(10000)->Unit(benchmark::kMicrosecond);

void BM_EvaluateTimedRotate(benchmark::State& state) {
    evaluate_case(state, Motion::timed_rotate, false, false);
}
BENCHMARK(BM_EvaluateTimedRotate)->Arg(10000)->Unit(benchmark::kMicrosecond);

void BM_EvaluateAlignedCurve(benchmark::State& state) {
    evaluate_case(state, Motion::aligned_curve, false, false);
}
BENCHMARK(BM_EvaluateAlignedCurve)->Arg(10000)->Unit(benchmark::kMicrosecond);

// The same with every loop sampled at 100 world-space points for drawing (1 M points a frame).
void BM_EvaluateAlignedCurveWithPaths(benchmark::State& state) {
    evaluate_case(state, Motion::aligned_curve, true, false);
}
BENCHMARK(BM_EvaluateAlignedCurveWithPaths)->Arg(10000)->Unit(benchmark::kMicrosecond);

// The same four through a plan: static runs folded, static chains' world matrices and the
// loops' local samples computed once.
void BM_PlannedStatic(benchmark::State& state) {
    evaluate_case(state, Motion::none, false, true);
}
BENCHMARK(BM_PlannedStatic)->Arg(10000)->Unit(benchmark::kMicrosecond);

void BM_PlannedTimedRotate(benchmark::State& state) {
    evaluate_case(state, Motion::timed_rotate, false, true);
}
BENCHMARK(BM_PlannedTimedRotate)->Arg(10000)->Unit(benchmark::kMicrosecond);

void BM_PlannedAlignedCurve(benchmark::State& state) {
    evaluate_case(state, Motion::aligned_curve, false, true);
}
BENCHMARK(BM_PlannedAlignedCurve)->Arg(10000)->Unit(benchmark::kMicrosecond);

void BM_PlannedAlignedCurveWithPaths(benchmark::State& state) {
    evaluate_case(state, Motion::aligned_curve, true, true);
}
BENCHMARK(BM_PlannedAlignedCurveWithPaths)->Arg(10000)->Unit(benchmark::kMicrosecond);

// Making the plan (once per loaded scene), with 100-point paths: what a load pays for the above.
void BM_MakePlan(benchmark::State& state) {
    const Scene scene = make_scene(static_cast<int>(state.range(0)), Motion::aligned_curve);
    for (auto _ : state) {
        const EvaluationPlan plan(scene);
        benchmark::DoNotOptimize(plan.constant_nodes());
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(scene.nodes.size()));
}
BENCHMARK(BM_MakePlan)->Arg(10000)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
