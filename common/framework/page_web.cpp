// What the lesson's page (common/web/shell.html) asks the running lesson, through ccall:
// its knobs' declarations, a knob change (the App::set path of --set and the overlay), the
// last frames' times and passes, and a screenshot. Strings come back as JSON.
#include <emscripten.h>

#include <cstdio>
#include <string>

#include "app.hpp"

namespace {

std::string g_reply;  // what the last call returned; the page copies it at once

const char* reply(std::string s) {
    g_reply = std::move(s);
    return g_reply.c_str();
}

std::string numberText(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

const char* kindName(ogl::Knob::Kind k) {
    switch (k) {
        case ogl::Knob::Kind::Flag: return "flag";
        case ogl::Knob::Kind::Choice: return "choice";
        case ogl::Knob::Kind::Number: return "number";
        case ogl::Knob::Kind::Text: return "text";
        case ogl::Knob::Kind::Vec3: return "vec3";
    }
    return "text";
}

}  // namespace

extern "C" {

// [{"name":..,"kind":..,"value":..,"default":..,"help":..,"choices":[..],"min":..,"max":..,"whole":..}, ...]
EMSCRIPTEN_KEEPALIVE const char* ogl_web_knobs() {
    ogl::App* app = ogl::App::current();
    if (!app) return reply("[]");
    std::string json = "[";
    for (const ogl::Knob& k : app->knobs()) {
        if (json.size() > 1) json += ",";
        json += "{\"name\":" + ogl::jsonString(k.name) + ",\"kind\":\"" + kindName(k.kind) + "\"";
        json += ",\"value\":" + ogl::jsonString(app->knob(k.name)) + ",\"default\":" + ogl::jsonString(k.defaultValue);
        json += ",\"help\":" + ogl::jsonString(k.help) + ",\"choices\":[";
        for (size_t i = 0; i < k.choices.size(); ++i) json += (i ? "," : "") + ogl::jsonString(k.choices[i]);
        json += "],\"min\":" + numberText(k.min) + ",\"max\":" + numberText(k.max);
        json += std::string(",\"whole\":") + (k.whole ? "true" : "false") + "}";
    }
    return reply(json + "]");
}

// "" when the knob takes the value from the next frame on, else why not.
EMSCRIPTEN_KEEPALIVE const char* ogl_web_set(const char* name, const char* value) {
    ogl::App* app = ogl::App::current();
    if (!app) return reply("the lesson is not running");
    std::string error;
    if (!app->set(name, value, &error)) return reply(error);
    return reply("");
}

// {"frame":N,"frame_ms":median of the last frames,"passes":{"scene":{"cpu_ms":..,"gpu_ms":..|null}}}
EMSCRIPTEN_KEEPALIVE const char* ogl_web_status() {
    ogl::App* app = ogl::App::current();
    if (!app) return reply("{\"frame\":-1}");
    std::string json = "{\"frame\":" + std::to_string(app->frameIndex()) + ",\"title\":" + ogl::jsonString(app->title());
    json += ",\"frame_ms\":" + numberText(ogl::percentile(app->recentFrameMs(), 0.5)) + ",\"passes\":{";
    bool first = true;
    for (const ogl::PassTimer::PassStats& p : app->passTimer().passes()) {
        // The newest sample whose GPU time is in (or the newest, where there are no GPU times).
        const ogl::PassTimer::Sample* s = nullptr;
        for (auto it = p.samples.rbegin(); it != p.samples.rend() && it - p.samples.rbegin() < 8; ++it)
            if (!s || (s->gpuMs < 0 && it->gpuMs >= 0)) s = &*it;
        if (!s || s->frame < app->frameIndex() - 8) continue;  // a pass the scene no longer runs
        json += std::string(first ? "" : ",") + ogl::jsonString(p.name) + ":{\"cpu_ms\":" + numberText(s->cpuMs) +
                ",\"gpu_ms\":" + (s->gpuMs >= 0 ? numberText(s->gpuMs) : std::string("null")) + "}";
        first = false;
    }
    return reply(json + "}}");
}

// Writes the end of the next frame to `path` in the page's file system (the test reads it).
EMSCRIPTEN_KEEPALIVE void ogl_web_screenshot(const char* path) {
    if (ogl::App* app = ogl::App::current()) app->requestScreenshot(path);
}

}  // extern "C"

namespace ogl::web {

EM_JS(void, tellPageLessonEnded, (int status), {
    if (typeof oglPage !== 'undefined' && oglPage.lessonEnded) oglPage.lessonEnded(status);
});

void lessonEnded(int status) { tellPageLessonEnded(status); }

}  // namespace ogl::web
