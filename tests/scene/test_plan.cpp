// EvaluationPlan: the planned evaluation gives evaluate()'s frame. evaluate() is the reference:
// it computes every world matrix straight from the operations, m = parent · op1(t) · op2(t) ·
// …, left to right, and samples each loop per frame.
#include <orrery/scene/plan.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>

#include <orrery/geometry/result.hpp>
#include <orrery/scene/curve.hpp>
#include <orrery/scene/frame.hpp>
#include <orrery/scene/transform.hpp>

using namespace orrery::scene;

namespace {

// A random scene value: `count` nodes in pre-order (each new node is a child of a random node on
// the path from the top group to the previous node), 0-4 operations each of every kind, 0-2
// model instances. Magnitudes stay where the dialect's scenes are: offsets up to 10, scales in
// [0.5, 2], loops of 4-7 points within 10 of the origin.
Scene random_scene(std::uint32_t seed, std::uint32_t count, bool animated) {
    std::mt19937 rng(seed);
    const auto uniform = [&](float lo, float hi) {
        return std::uniform_real_distribution<float>(lo, hi)(rng);
    };
    const auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
    const auto vec = [&](float r) {
        return glm::vec3(uniform(-r, r), uniform(-r, r), uniform(-r, r));
    };
    const auto unit = [&] {
        glm::vec3 v(0.0F);
        while (glm::length(v) < 0.1F) {
            v = vec(1.0F);
        }
        return glm::normalize(v);
    };
    Scene s;
    s.camera.position = {5, 5, 5};
    s.models.push_back(FileEntry{"a.3d", "a.3d", 1});
    s.models.push_back(FileEntry{"b.3d", "b.3d", 2});
    std::vector<std::uint32_t> path; // the top group ... the previous node
    for (std::uint32_t i = 0; i < count; ++i) {
        Node n;
        if (i > 0) {
            path.resize(1 + static_cast<std::size_t>(pick(static_cast<int>(path.size()))));
            n.parent = path.back();
            n.depth = static_cast<std::uint32_t>(path.size());
        }
        path.push_back(i);
        n.first_op = static_cast<std::uint32_t>(s.ops.size());
        n.op_count = static_cast<std::uint32_t>(pick(5));
        for (std::uint32_t k = 0; k < n.op_count; ++k) {
            switch (pick(animated ? 5 : 3)) {
            case 0:
                s.ops.emplace_back(Translate{vec(10.0F)});
                break;
            case 1:
                s.ops.emplace_back(Rotate{uniform(-360.0F, 360.0F), unit()});
                break;
            case 2:
                s.ops.emplace_back(
                    Scale{{uniform(0.5F, 2.0F), uniform(0.5F, 2.0F), uniform(0.5F, 2.0F)}});
                break;
            case 3:
                s.ops.emplace_back(TimedRotate{uniform(0.5F, 20.0F), unit()});
                break;
            default: {
                CurveTranslate c{uniform(1.0F, 30.0F), pick(2) == 1, {}};
                for (int p = 0, points = 4 + pick(4); p < points; ++p) {
                    c.points.push_back(vec(10.0F));
                }
                s.ops.emplace_back(std::move(c));
            }
            }
        }
        n.first_instance = static_cast<std::uint32_t>(s.instances.size());
        n.instance_count = static_cast<std::uint32_t>(pick(3));
        for (std::uint32_t k = 0; k < n.instance_count; ++k) {
            ModelInstance m;
            m.model = static_cast<std::uint32_t>(pick(2));
            if (pick(2) == 1) {
                m.texture = 0U;
            }
            m.material.diffuse = glm::vec3(uniform(0.0F, 1.0F));
            m.material.shininess = uniform(0.0F, 128.0F);
            s.instances.push_back(m);
        }
        s.nodes.push_back(n);
    }
    return s;
}

// The largest |a - b| over the entries, relative to max(1, the largest |entry| of b).
float relative_difference(const glm::mat4& a, const glm::mat4& b) {
    float diff = 0.0F;
    float size = 1.0F;
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            diff = std::max(diff, std::abs(a[c][r] - b[c][r]));
            size = std::max(size, std::abs(b[c][r]));
        }
    }
    return diff / size;
}

// How far the planned frame is from the reference; fails on anything but rounding.
struct Difference {
    float matrix = 0.0F; ///< relative_difference over node_world (draws hold the same matrices)
    float point = 0.0F;  ///< over curve_points, relative to max(1, |reference point|)
};

Difference compare(const Frame& planned, const Frame& reference) {
    Difference d;
    REQUIRE(planned.node_world.size() == reference.node_world.size());
    for (std::size_t i = 0; i < planned.node_world.size(); ++i) {
        d.matrix =
            std::max(d.matrix, relative_difference(planned.node_world[i], reference.node_world[i]));
    }
    REQUIRE(planned.draws.size() == reference.draws.size());
    for (std::size_t i = 0; i < planned.draws.size(); ++i) {
        const Draw& p = planned.draws[i];
        const Draw& r = reference.draws[i];
        CHECK(p.model == r.model);
        CHECK(p.texture == r.texture);
        CHECK(p.material == r.material);
        CHECK(p.node == r.node);
        CHECK(p.instance == r.instance);
        CHECK(p.world == planned.node_world[p.node]);
    }
    REQUIRE(planned.curves.size() == reference.curves.size());
    for (std::size_t i = 0; i < planned.curves.size(); ++i) {
        CHECK(planned.curves[i].node == reference.curves[i].node);
        CHECK(planned.curves[i].first == reference.curves[i].first);
        CHECK(planned.curves[i].count == reference.curves[i].count);
    }
    REQUIRE(planned.curve_points.size() == reference.curve_points.size());
    for (std::size_t i = 0; i < planned.curve_points.size(); ++i) {
        const glm::vec3 r = reference.curve_points[i];
        d.point = std::max(d.point, glm::length(planned.curve_points[i] - r) /
                                        std::max(1.0F, glm::length(r)));
    }
    CHECK((planned.time == reference.time ||
           (std::isnan(planned.time) && std::isnan(reference.time))));
    CHECK(planned.camera.view == reference.camera.view);
    CHECK(planned.camera.projection == reference.camera.projection);
    CHECK(planned.lights == reference.lights);
    return d;
}

// The tolerance for the planned frame against the reference. The plan multiplies each run of
// static operations together before the frame (T1·T2 once, then M·(T1·T2) per frame, where the
// reference computes (M·T1)·T2) and evaluates curve segments as polynomials in Horner form
// instead of blending their four points, so the two round differently: each product or sum
// rounds to within ε = 2^-23 of the value it forms, and a chain of d nodes with up to 4
// operations each forms up to 4d products, each entry of size up to the matrix's largest. Over
// these scenes (d up to ~12, |entries| up to ~1e3) the observed relative difference is up to
// ~4e-6 for matrices and ~9e-6 for path points (~75 ε); 2e-5 = 168 ε leaves room for other seeds
// and compilers, and is still far below a visible error (2e-5 of a 1 000-unit scene drawn 1 280
// pixels wide is 1/40 of a pixel).
constexpr float tolerance = 2e-5F;

} // namespace

TEST_CASE("plan: random animated scenes evaluate as the reference to float rounding") {
    Difference worst;
    for (std::uint32_t seed = 1; seed <= 40; ++seed) {
        const Scene s = random_scene(seed, 200, true);
        const EvaluationPlan plan(s);
        Frame planned;
        for (double t : {0.0, 0.37, 2.5, 61.0, -13.25, 1e4}) {
            CAPTURE(seed);
            CAPTURE(t);
            evaluate_into(s, plan, t, planned);
            const Difference d = compare(planned, evaluate(s, t));
            CHECK(d.matrix <= tolerance);
            CHECK(d.point <= tolerance);
            worst.matrix = std::max(worst.matrix, d.matrix);
            worst.point = std::max(worst.point, d.point);
        }
    }
    MESSAGE("largest relative difference: matrices " << worst.matrix << ", path points "
                                                     << worst.point);
    // The frames are not trivially equal: animation moved things between the instants.
    const Scene s = random_scene(7, 200, true);
    CHECK(evaluate(s, 0.0).node_world != evaluate(s, 2.5).node_world);
}

TEST_CASE("plan: the course's carried align rule evaluates as the reference to float rounding") {
    // AlignRule::CarriedUp replays up to a lap of frames; both sides replay the same frames, from
    // tangents that differ by float rounding (Horner against blending), and each replay step
    // projects Y onto the plane across the new tangent, which does not amplify such differences.
    const EvaluateOptions options{.align = {.rule = AlignRule::CarriedUp}};
    Difference worst;
    for (std::uint32_t seed = 1; seed <= 10; ++seed) {
        const Scene s = random_scene(seed, 100, true);
        const EvaluationPlan plan(s);
        Frame planned;
        for (double t : {0.0, 0.37, 2.5, 61.0, -13.25}) {
            CAPTURE(seed);
            CAPTURE(t);
            evaluate_into(s, plan, t, planned, options);
            const Difference d = compare(planned, evaluate(s, t, options));
            CHECK(d.matrix <= tolerance);
            worst.matrix = std::max(worst.matrix, d.matrix);
        }
    }
    MESSAGE("largest relative difference: matrices " << worst.matrix);
    // The rule changes the frames of these scenes (they have aligned curves).
    const Scene s = random_scene(7, 100, true);
    CHECK(evaluate(s, 2.5, options).node_world != evaluate(s, 2.5).node_world);
}

TEST_CASE("plan: a static scene's frame is bit-identical, its nodes all constant") {
    for (std::uint32_t seed = 1; seed <= 20; ++seed) {
        const Scene s = random_scene(seed, 300, false);
        const EvaluationPlan plan(s);
        CHECK(plan.constant_nodes() == s.nodes.size());
        Frame planned;
        evaluate_into(s, plan, 3.0, planned);
        const Frame reference = evaluate(s, 3.0);
        CHECK(planned.node_world == reference.node_world);
        REQUIRE(planned.draws.size() == reference.draws.size());
        for (std::size_t i = 0; i < planned.draws.size(); ++i) {
            CHECK(planned.draws[i].world == reference.draws[i].world);
        }
    }
}

TEST_CASE("plan: the frame does not depend on what the reused Frame held") {
    const Scene big = random_scene(3, 400, true);
    const Scene small = random_scene(4, 50, true);
    const EvaluationPlan big_plan(big);
    const EvaluationPlan small_plan(small);
    Frame reused;
    evaluate_into(big, big_plan, 1.5, reused);
    evaluate_into(small, small_plan, 2.0, reused);
    Frame fresh;
    evaluate_into(small, small_plan, 2.0, fresh);
    CHECK(reused.node_world == fresh.node_world);
    CHECK(reused.curve_points == fresh.curve_points);
    REQUIRE(reused.draws.size() == fresh.draws.size());
    for (std::size_t i = 0; i < fresh.draws.size(); ++i) {
        CHECK(reused.draws[i].world == fresh.draws[i].world);
        CHECK(reused.draws[i].instance == fresh.draws[i].instance);
    }
    // Sized from a larger frame, the buffers are reused, not reallocated.
    const auto* before = reused.draws.data();
    evaluate_into(small, small_plan, 2.5, reused);
    CHECK(reused.draws.data() == before);
}

TEST_CASE("plan: options - no paths, or another sample count than planned") {
    const Scene s = random_scene(11, 150, true);
    const EvaluationPlan plan(s); // 100 samples per loop
    Frame planned;
    EvaluateOptions none;
    none.curves = false;
    evaluate_into(s, plan, 4.0, planned, none);
    CHECK(planned.curves.empty());
    CHECK(planned.curve_points.empty());
    CHECK(compare(planned, evaluate(s, 4.0, none)).matrix <= tolerance);
    // Another count than planned is sampled per frame: still the reference's points.
    EvaluateOptions seven;
    seven.curve_samples = 7;
    evaluate_into(s, plan, 4.0, planned, seven);
    const Frame reference = evaluate(s, 4.0, seven);
    REQUIRE_FALSE(reference.curves.empty());
    CHECK(compare(planned, reference).point <= tolerance);
    // A plan made without paths still draws them when asked.
    const EvaluationPlan bare(s, none);
    evaluate_into(s, bare, 4.0, planned);
    CHECK(compare(planned, evaluate(s, 4.0)).point <= tolerance);
}

TEST_CASE("plan: valid for a copy of the scene, refused for a scene of another shape") {
    const Scene s = random_scene(5, 100, true);
    const EvaluationPlan plan(s);
    const Scene copy = s;
    Frame a;
    Frame b;
    evaluate_into(s, plan, 9.0, a);
    evaluate_into(copy, plan, 9.0, b);
    CHECK(a.node_world == b.node_world);
    const Scene other = random_scene(6, 101, true);
    CHECK_THROWS_AS(evaluate_into(other, plan, 9.0, a), orrery::PreconditionError);
    // The empty plan is the empty scene's.
    Frame empty;
    evaluate_into(Scene{}, EvaluationPlan{}, 0.0, empty);
    CHECK(empty.draws.empty());
    CHECK(empty.node_world.empty());
}

TEST_CASE("plan: a non-finite t evaluates as t = 0, as evaluate() does") {
    const Scene s = random_scene(8, 100, true);
    const EvaluationPlan plan(s);
    Frame planned;
    for (double t :
         {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
        evaluate_into(s, plan, t, planned);
        CHECK(compare(planned, evaluate(s, t)).matrix <= tolerance);
    }
}

TEST_CASE("plan: aligned loops along world up and with a standing point use align_basis' frames") {
    // The plan makes every aligned basis in one branch-free loop (plan.cpp align_bases()): the
    // same operations as align_basis(), so the parallel-to-up fallback and the identity for a
    // zero tangent must come out as the reference's. A loop on the Y axis has vertical tangents
    // everywhere (the fallback); a tilted loop takes the ordinary path; four equal points have a
    // zero tangent (the identity: the plan's polynomial is exactly 0 there, while evaluate()'s
    // basis weights leave a rounding residue whose direction is arbitrary, so that one is
    // checked on the plan alone).
    const auto scene_of = [](const std::vector<std::vector<glm::vec3>>& loops) {
        Scene s;
        s.camera.position = {5, 5, 5};
        for (const std::vector<glm::vec3>& points : loops) {
            Node n; // each a top node: its world matrix is its own transform's
            n.first_op = static_cast<std::uint32_t>(s.ops.size());
            n.op_count = 2;
            s.ops.emplace_back(CurveTranslate{3.0, true, points});
            s.ops.emplace_back(Scale{glm::vec3(0.5F)});
            s.nodes.push_back(n);
        }
        return s;
    };
    const Scene s = scene_of({{{0, 0, 0}, {0, 1, 0}, {0, 3, 0}, {0, 1.5F, 0}},
                              {{0, 0, 4}, {4, 1, 0}, {0, 0, -4}, {-4, 2, 0}}});
    const Scene standing = scene_of({{{2, 1, 0}, {2, 1, 0}, {2, 1, 0}, {2, 1, 0}}});
    const EvaluationPlan plan(s);
    const EvaluationPlan standing_plan(standing);
    Frame planned;
    for (double t : {0.0, 0.4, 1.1, 2.9}) {
        CAPTURE(t);
        evaluate_into(s, plan, t, planned);
        CHECK(compare(planned, evaluate(s, t)).matrix <= tolerance);
        // The vertical loop's X is vertical (times the scale), its Z the fallback's X x (0, 0, 1).
        CHECK(std::abs(std::abs(planned.node_world[0][0].y) - 0.5F) <= 1e-6F);
        CHECK(std::abs(std::abs(planned.node_world[0][2].x) - 0.5F) <= 1e-6F);
        evaluate_into(standing, standing_plan, t, planned);
        CHECK(planned.node_world[0] == glm::mat4(glm::vec4(0.5F, 0, 0, 0), glm::vec4(0, 0.5F, 0, 0),
                                                 glm::vec4(0, 0, 0.5F, 0), glm::vec4(2, 1, 0, 1)));
    }
}
