// engine SCENE --inspect [--time T]: the scene evaluated at T, as JSON on stdout. The schema is
// documented in docs/inspect.md; keep the two in step.
#include "options.hpp"

#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include <orrery/scene/frame.hpp>
#include <orrery/scene/scene.hpp>

#include "json_writer.hpp"

namespace orrery::engine {

namespace {

const char* type_name(scene::LightType type) {
    switch (type) {
    case scene::LightType::Point:
        return "point";
    case scene::LightType::Directional:
        return "directional";
    case scene::LightType::Spot:
        return "spot";
    }
    return "point";
}

void write_files(JsonWriter& json, const std::vector<scene::FileEntry>& files) {
    json.begin_array();
    for (const scene::FileEntry& f : files) {
        json.begin_object();
        json.key("file").value(f.file);
        json.key("path").value(f.path.string());
        json.key("line").value(f.line);
        json.end_object();
    }
    json.end_array();
}

void write_frame(std::ostream& out, const scene::Scene& s, const scene::Frame& frame) {
    JsonWriter json(out);
    json.begin_object();
    json.key("format").value("orrery-inspect");
    json.key("version").value(1);
    json.key("scene").value(s.source.string());
    json.key("time").value(frame.time);
    json.key("window").begin_object();
    json.key("width").value(s.window.width);
    json.key("height").value(s.window.height);
    json.end_object();

    json.key("camera").begin_object();
    const scene::Camera& pose = frame.camera.pose;
    json.key("position").value(pose.position);
    json.key("lookAt").value(pose.look_at);
    json.key("up").value(pose.up);
    json.key("fov").value(pose.fov_degrees);
    json.key("near").value(pose.z_near);
    json.key("far").value(pose.z_far);
    json.key("view").value(frame.camera.view);
    json.key("projection").value(frame.camera.projection);
    json.end_object();

    json.key("lit").value(frame.lit);
    json.key("globalAmbient").value(frame.global_ambient);
    json.key("lights").begin_array();
    for (const scene::Light& l : frame.lights) {
        json.begin_object();
        json.key("type").value(type_name(l.type));
        json.key("line").value(l.line);
        if (l.type != scene::LightType::Directional) {
            json.key("position").value(l.position);
        }
        if (l.type != scene::LightType::Point) {
            json.key("direction").value(l.direction);
        }
        if (l.type == scene::LightType::Spot) {
            json.key("cutoff").value(l.cutoff_degrees);
            json.key("outerCutoff").value(l.outer_cutoff_degrees);
        }
        json.key("diffuse").value(l.diffuse);
        json.key("specular").value(l.specular);
        json.key("ambient").value(l.ambient);
        if (l.type != scene::LightType::Directional) {
            json.key("constant").value(l.constant);
            json.key("linear").value(l.linear);
            json.key("quadratic").value(l.quadratic);
        }
        json.end_object();
    }
    json.end_array();

    json.key("models");
    write_files(json, s.models);
    json.key("textures");
    write_files(json, s.textures);

    json.key("draws").begin_array();
    for (const scene::Draw& d : frame.draws) {
        json.begin_object();
        json.key("model").value(s.models[d.model].file);
        json.key("modelIndex").value(d.model);
        if (d.texture) {
            json.key("texture").value(s.textures[*d.texture].file);
            json.key("textureIndex").value(*d.texture);
        } else {
            json.key("texture").null();
            json.key("textureIndex").null();
        }
        json.key("node").value(d.node);
        json.key("line").value(s.instances[d.instance].line);
        json.key("world").value(d.world);
        json.key("material").begin_object();
        json.key("diffuse").value(d.material.diffuse);
        json.key("ambient").value(d.material.ambient);
        json.key("specular").value(d.material.specular);
        json.key("emissive").value(d.material.emissive);
        json.key("shininess").value(d.material.shininess);
        json.end_object();
        json.end_object();
    }
    json.end_array();

    json.key("curves").begin_array();
    for (const scene::CurvePath& c : frame.curves) {
        json.begin_object();
        json.key("node").value(c.node);
        json.key("points").begin_array();
        for (std::uint32_t k = 0; k < c.count; ++k) {
            json.value(frame.curve_points[c.first + k]);
        }
        json.end_array();
        json.end_object();
    }
    json.end_array();
    json.end_object();
    json.finish();
}

} // namespace

void add_inspect_options(CLI::App& app, Options& options) {
    app.add_flag("--inspect", options.inspect,
                 "Print the scene evaluated at --time (default 0) as JSON on stdout: camera "
                 "matrices, lights, draws, curves (schema: docs/inspect.md). Model files are "
                 "checked to exist but not read");
    app.add_option("--pick", options.pick,
                   "With --inspect: what is drawn at pixel X,Y (from the top left) of the picture "
                   "at --time, of --size or the scene's <window>: its group, model, XML line, "
                   "depth and world position as JSON, null for the background (docs/inspect.md). "
                   "Renders off-screen (OSMesa) and reads the models");
}

int run_inspect(const Options& options) {
    if (!options.pick.empty()) {
        return run_pick(options);
    }
    const scene::LoadReport report = scene::load_scene_report(options.scene);
    if (!report.ok()) {
        print_errors(report.errors);
        return exit_bad_input;
    }
    const scene::Frame frame = scene::evaluate(*report.scene, options.time.value_or(0.0));
    // Build the whole document first, so a failure cannot leave half a document on stdout.
    std::ostringstream text;
    write_frame(text, *report.scene, frame);
    std::cout << text.str();
    std::cout.flush();
    if (!std::cout) {
        return fail("cannot write to stdout");
    }
    return 0;
}

} // namespace orrery::engine
