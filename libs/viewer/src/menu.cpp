#include <orrery/viewer/menu.hpp>

#include <string>
#include <variant>

#include <fmt/format.h>
#include <imgui.h>

namespace orrery::viewer {

using stage::CameraMode;
using stage::CameraPose;
using stage::CameraRig;

namespace {

std::string vec(glm::vec3 v) {
    return fmt::format("({:.3g}, {:.3g}, {:.3g})", v.x, v.y, v.z);
}

std::string describe(const scene::TransformOp& op) {
    if (const auto* t = std::get_if<scene::Translate>(&op)) {
        return "translate " + vec(t->offset);
    }
    if (const auto* r = std::get_if<scene::Rotate>(&op)) {
        return fmt::format("rotate {:.4g} deg about {}", r->angle_degrees, vec(r->axis));
    }
    if (const auto* s = std::get_if<scene::Scale>(&op)) {
        return "scale " + vec(s->factors);
    }
    if (const auto* r = std::get_if<scene::TimedRotate>(&op)) {
        return fmt::format("rotate once every {:.4g} s about {}", r->period_seconds, vec(r->axis));
    }
    const auto& c = std::get<scene::CurveTranslate>(op);
    return fmt::format("Catmull-Rom loop, {} points, {:.4g} s{}", c.points.size(), c.period_seconds,
                       c.align ? ", aligned" : "");
}

std::string file_name(const scene::FileEntry& entry) {
    return entry.file;
}

// Whether `node` is the selected group or one of its ancestors.
bool on_selection_path(const MenuState& state, const scene::Scene& s, std::uint32_t node) {
    if (!state.selection) {
        return false;
    }
    for (std::uint32_t n = state.selection->node; n != scene::no_parent && n < s.nodes.size();
         n = s.nodes[n].parent) {
        if (n == node) {
            return true;
        }
    }
    return false;
}

void draw_node(const MenuState& state, const MenuContext& context, std::uint32_t index) {
    const scene::Scene& s = context.scene.scene;
    const scene::Node& node = s.nodes[index];
    const auto& children = state.children[index];
    std::string label = fmt::format("group, line {}", node.line);
    if (node.instance_count > 0) {
        const auto& first = s.instances[node.first_instance];
        label += ": " + file_name(s.models[first.model]);
        if (node.instance_count > 1) {
            label += fmt::format(" +{}", node.instance_count - 1);
        }
    }
    if (!children.empty()) {
        label += fmt::format("  [{} groups]", children.size());
    }
    ImGui::PushID(static_cast<int>(index));
    if (state.expand_all && node.depth < 2) {
        ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    }
    const bool selected = state.selection && state.selection->node == index;
    if (state.reveal_selection && on_selection_path(state, s, index)) {
        ImGui::SetNextItemOpen(true, ImGuiCond_Always);
    }
    ImGuiTreeNodeFlags flags = children.empty() && node.op_count == 0 && node.instance_count == 0
                                   ? ImGuiTreeNodeFlags_Leaf
                                   : 0;
    if (selected) {
        flags |= ImGuiTreeNodeFlags_Selected;
    }
    const bool open = ImGui::TreeNodeEx(label.c_str(), flags);
    if (selected && state.reveal_selection) {
        ImGui::SetScrollHereY(0.3f);
    }
    if (open) {
        if (index < context.frame.node_world.size()) {
            const glm::vec3 at(context.frame.node_world[index][3]);
            ImGui::TextDisabled("world origin %s", vec(at).c_str());
        }
        for (const scene::TransformOp& op : s.ops_of(node)) {
            ImGui::BulletText("%s", describe(op).c_str());
        }
        for (const scene::ModelInstance& instance : s.instances_of(node)) {
            std::string text = "model " + file_name(s.models[instance.model]);
            if (instance.texture) {
                text += ", texture " + file_name(s.textures[*instance.texture]);
            }
            ImGui::BulletText("%s", text.c_str());
        }
        // A belt of thousands of groups: only the rows on screen are drawn.
        ImGuiListClipper clipper;
        clipper.Begin(static_cast<int>(children.size()));
        if (state.reveal_selection) {
            // The child on the way to the selection is drawn even when it is off screen, so that
            // it can open and scroll into view.
            for (std::size_t i = 0; i < children.size(); ++i) {
                if (on_selection_path(state, s, children[i])) {
                    clipper.ForceDisplayRangeByIndices(static_cast<int>(i),
                                                       static_cast<int>(i) + 1);
                }
            }
        }
        while (clipper.Step()) {
            for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
                draw_node(state, context, children[static_cast<std::size_t>(i)]);
            }
        }
        ImGui::TreePop();
    }
    ImGui::PopID();
}

void selection_section(MenuState& state, const MenuContext& context) {
    const stage::PickHit& hit = *state.selection;
    const scene::Scene& s = context.scene.scene;
    ImGui::Text("model %s", hit.model < s.models.size() ? s.models[hit.model].file.c_str() : "?");
    ImGui::Text("XML line %d, group line %d", hit.line,
                hit.node < s.nodes.size() ? s.nodes[hit.node].line : 0);
    if (hit.draw < context.frame.draws.size()) {
        const glm::vec3 origin(context.frame.draws[hit.draw].world[3]);
        ImGui::Text("world position %s", vec(origin).c_str());
    }
    ImGui::TextDisabled("clicked point %s, %.3g from the eye", vec(hit.world).c_str(),
                        static_cast<double>(hit.view_depth));
    if (ImGui::Button("clear selection (Esc)")) {
        state.clear_selection_requested = true;
    }
}

void time_section(MenuState& state) {
    ImGui::Checkbox("paused (P)", &state.paused);
    ImGui::SameLine();
    if (ImGui::Button("restart")) {
        state.time = 0.0;
    }
    ImGui::SliderFloat("speed", &state.speed, -4.0f, 4.0f, "%.2fx");
    float t = static_cast<float>(state.time);
    if (ImGui::SliderFloat("time (s)", &t, 0.0f, state.scrub_range, "%.2f")) {
        state.time = static_cast<double>(t);
    }
}

void camera_section(MenuState& state, CameraRig& rig) {
    int mode = static_cast<int>(rig.mode());
    const char* modes[] = {"scene (1)", "fly (2)", "orbit (3)"};
    if (ImGui::Combo("mode", &mode, modes, 3)) {
        rig.set_mode(static_cast<CameraMode>(mode));
    }
    float fov = rig.fov();
    if (ImGui::SliderFloat("fov", &fov, 5.0f, 150.0f, "%.1f deg")) {
        rig.set_fov(fov);
    }
    float speed = rig.fly().speed();
    if (ImGui::SliderFloat("fly speed", &speed, 0.1f, 200.0f, "%.1f /s",
                           ImGuiSliderFlags_Logarithmic)) {
        rig.fly().set_speed(speed);
    }
    float sensitivity = rig.fly().sensitivity();
    if (ImGui::SliderFloat("mouse", &sensitivity, 0.01f, 1.0f, "%.2f deg/px")) {
        rig.fly().set_sensitivity(sensitivity);
        rig.orbit().set_sensitivity(sensitivity * 2.0f);
    }
    const CameraPose pose = rig.pose();
    ImGui::TextDisabled("eye %s", vec(pose.position).c_str());
    ImGui::TextDisabled("looking at %s", vec(pose.look_at).c_str());
    if (ImGui::Button("back to the scene's camera")) {
        state.reset_camera_requested = true;
    }
}

void views_section(MenuState& state, const MenuContext& context) {
    // The course look lights per vertex as the course's fixed-function engine
    // (docs/CONFORMANCE.md); it has no post-processing.
    int look = static_cast<int>(state.view.look);
    if (ImGui::Combo("look", &look, "modern\0course (fixed-function GL)\0")) {
        state.view.look = static_cast<render::Look>(look);
    }
    ImGui::Checkbox("wireframe", &state.view.wireframe);
    ImGui::SameLine();
    ImGui::Checkbox("normals", &state.view.normals);
    ImGui::SameLine();
    ImGui::Checkbox("axes", &state.view.axes);
    ImGui::SameLine();
    ImGui::Checkbox("curves", &state.view.paths);
    ImGui::SliderFloat("explode", &state.view.explode, 0.0f, 2.0f, "%.3f");
    ImGui::SliderFloat("normal length", &state.view.normal_length, 0.01f, 2.0f, "%.2f",
                       ImGuiSliderFlags_Logarithmic);
    ImGui::Checkbox("textures", &state.switches.textures);
    ImGui::SameLine();
    ImGui::Checkbox("instancing", &state.view.instancing);
    ImGui::SameLine();
    ImGui::Checkbox("culling", &state.view.culling);
    ImGui::SameLine();
    ImGui::Checkbox("LOD", &state.view.lod);
    if (context.scene.scene.skybox) {
        ImGui::SameLine();
        ImGui::Checkbox("sky", &state.view.sky);
    }
    const auto& lights = context.scene.scene.lights;
    state.switches.lights_enabled.resize(lights.size(), true);
    state.switches.shadows_enabled.resize(lights.size(), true);
    bool any_shadows = false;
    for (const scene::Light& light : lights) {
        any_shadows = any_shadows || light.shadows;
    }
    if (any_shadows) {
        ImGui::Checkbox("shadows", &state.view.shadows);
    }
    for (std::size_t i = 0; i < lights.size(); ++i) {
        static const char* kinds[] = {"point", "directional", "spot"};
        const std::string label = fmt::format(
            "light {} ({}, line {})", i, kinds[static_cast<int>(lights[i].type)], lights[i].line);
        bool on = state.switches.lights_enabled[i];
        if (ImGui::Checkbox(label.c_str(), &on)) {
            state.switches.lights_enabled[i] = on;
        }
        if (lights[i].shadows) {
            ImGui::SameLine();
            bool shadowed = state.switches.shadows_enabled[i];
            if (ImGui::Checkbox(fmt::format("shadows##{}", i).c_str(), &shadowed)) {
                state.switches.shadows_enabled[i] = shadowed;
            }
        }
    }
    if (lights.empty()) {
        ImGui::TextDisabled("the scene has no lights (drawn unlit)");
    }
}

void post_section(MenuPost& post) {
    ImGui::Checkbox("HDR post-processing (off: plain sRGB)", &post.enabled);
    if (!post.enabled) {
        return;
    }
    postfx::Settings& s = post.settings;
    int bloom = static_cast<int>(s.bloom);
    const char* blooms[] = {"off", "ping-pong Gaussian", "mip chain"};
    if (ImGui::Combo("bloom", &bloom, blooms, 3)) {
        s.bloom = static_cast<postfx::BloomMode>(bloom);
    }
    ImGui::SliderFloat("threshold", &s.threshold, 0.0f, 4.0f, "%.2f");
    ImGui::SliderFloat("knee", &s.knee, 0.0f, 2.0f, "%.2f");
    ImGui::SliderFloat("strength", &s.strength, 0.0f, 4.0f, "%.2f");
    if (s.bloom == postfx::BloomMode::PingPong) {
        ImGui::SliderInt("passes", &s.blur_passes, 0, 64);
        ImGui::SliderFloat("tap offset", &s.tap_offset, 0.25f, 8.0f, "%.2f texels");
    } else if (s.bloom == postfx::BloomMode::Chain) {
        ImGui::SliderInt("levels", &s.chain_levels, 1, 16);
        ImGui::Checkbox("Karis average", &s.karis_average);
    }
    int mapper = static_cast<int>(s.tone_mapper);
    const char* mappers[] = {"none", "exposure", "Reinhard", "ACES"};
    if (ImGui::Combo("tone mapper", &mapper, mappers, 4)) {
        s.tone_mapper = static_cast<postfx::ToneMapper>(mapper);
    }
    ImGui::SliderFloat("exposure", &s.exposure, 0.05f, 8.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
    ImGui::SliderFloat("gamma", &s.gamma, 1.0f, 3.0f, "%.2f");
    if (ImGui::Button("postfx defaults")) {
        s = postfx::Settings{};
    }
}

void expand(const MenuState& state) {
    if (state.expand_all) {
        ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    }
}

} // namespace

std::vector<std::vector<std::uint32_t>> node_children(const scene::Scene& scene) {
    std::vector<std::vector<std::uint32_t>> children(scene.nodes.size());
    for (std::uint32_t i = 0; i < scene.nodes.size(); ++i) {
        const auto parent = scene.nodes[i].parent;
        if (parent != scene::no_parent) {
            children[parent].push_back(i);
        }
    }
    return children;
}

void draw_menu(MenuState& state, CameraRig& rig, const MenuContext& context) {
    if (!state.visible) {
        return;
    }
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(380, 0), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(0.85f);
    if (!ImGui::Begin("Orrery (F1)", &state.visible)) {
        ImGui::End();
        return;
    }
    ImGui::Text("%.2f ms  %.1f FPS", static_cast<double>(context.frame_ms),
                static_cast<double>(context.fps));
    ImGui::Text("%zu draw calls, %zu objects, %zu triangles", context.stats.mesh_draw_calls,
                context.stats.objects, context.stats.triangles);
    ImGui::Text("culled: %zu objects, %zu triangles", context.stats.objects_culled,
                context.stats.triangles_culled);
    ImGui::Text("LOD: %zu objects (%zu impostors), %zu triangles saved", context.stats.lod_objects,
                context.stats.impostors, context.stats.lod_triangles_saved);
    // GPU milliseconds per pass (timer queries) of a recent timed frame; a pass it did not run
    // is left out.
    std::string passes = context.passes_every > 1
                             ? fmt::format("GPU ms (one frame in {}):", context.passes_every)
                             : std::string("GPU ms:");
    for (std::size_t p = 0; p < render::pass_count; ++p) {
        if (context.passes.ms[p] >= 0.0) {
            passes += fmt::format(" {} {:.2f}", render::to_string(static_cast<render::Pass>(p)),
                                  context.passes.ms[p]);
        }
    }
    ImGui::TextUnformatted(passes.c_str());
    ImGui::TextDisabled("%s", context.gl_info.c_str());
    if (context.reload_error) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.35f, 1.0f));
        ImGui::TextWrapped("reload failed, showing the last good scene:\n%s",
                           context.reload_error->describe().c_str());
        ImGui::PopStyleColor();
    }
    if (!state.message.empty()) {
        ImGui::TextWrapped("%s", state.message.c_str());
    }
    if (ImGui::Button("reload (F5)")) {
        state.reload_requested = true;
    }
    ImGui::SameLine();
    if (ImGui::Button("screenshot (F12)")) {
        state.screenshot_requested = true;
    }
    if (state.selection) {
        if (ImGui::CollapsingHeader("Selection", ImGuiTreeNodeFlags_DefaultOpen)) {
            selection_section(state, context);
        }
    } else {
        ImGui::TextDisabled("click an object to select it");
    }
    expand(state);
    if (ImGui::CollapsingHeader("Time", ImGuiTreeNodeFlags_DefaultOpen)) {
        time_section(state);
    }
    expand(state);
    if (ImGui::CollapsingHeader("Camera", ImGuiTreeNodeFlags_DefaultOpen)) {
        camera_section(state, rig);
    }
    expand(state);
    if (ImGui::CollapsingHeader("Views")) {
        views_section(state, context);
    }
    expand(state);
    if (ImGui::CollapsingHeader("Post-processing")) {
        post_section(state.post);
    }
    expand(state);
    if (state.reveal_selection && state.selection) {
        ImGui::SetNextItemOpen(true, ImGuiCond_Always);
    }
    if (ImGui::CollapsingHeader("Scene tree")) {
        if (!context.scene.scene.nodes.empty()) {
            draw_node(state, context, 0);
        }
    }
    state.reveal_selection = false;
    ImGui::End();
}

} // namespace orrery::viewer
