#include "overlay.hpp"

#include <GL/glew.h>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>

#include "app.hpp"
#include "passes.hpp"

namespace ogl {

namespace {

// ImGui's own OpenGL 3 backend resolves GL through a loader of its own (libGL's
// glXGetProcAddressARB), which reaches nothing under OSMesa; these few lines draw ImGui's lists
// with the functions GLEW loaded, on every backend.
const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec2 Position;
layout(location = 1) in vec2 UV;
layout(location = 2) in vec4 Color;
uniform mat4 ProjMtx;
out vec2 Frag_UV;
out vec4 Frag_Color;
void main() {
    Frag_UV = UV;
    Frag_Color = Color;
    gl_Position = ProjMtx * vec4(Position.xy, 0, 1);
}
)";
const char* kFragmentShader = R"(#version 330 core
in vec2 Frag_UV;
in vec4 Frag_Color;
uniform sampler2D Texture;
layout(location = 0) out vec4 Out_Color;
void main() { Out_Color = Frag_Color * texture(Texture, Frag_UV.st); }
)";

GLuint compile(GLenum type, const char* source, std::string& error) {
    GLuint shader = glCreateShader(type);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[1024] = {};
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        error = std::string("the overlay's shader does not compile: ") + log;
        glDeleteShader(shader);
        return 0;
    }
    return shader;
}

// The GL state the overlay changes, put back after it drew.
struct SavedState {
    GLint program, texture, activeTexture, vertexArray, arrayBuffer, viewport[4], scissorBox[4];
    GLint blendSrcRgb, blendDstRgb, blendSrcAlpha, blendDstAlpha, blendEqRgb, blendEqAlpha, polygonMode[2];
    GLboolean blend, cull, depth, stencil, scissor;
    void save() {
        glGetIntegerv(GL_CURRENT_PROGRAM, &program);
        glGetIntegerv(GL_ACTIVE_TEXTURE, &activeTexture);
        glActiveTexture(GL_TEXTURE0);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture);
        glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertexArray);
        glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &arrayBuffer);
        glGetIntegerv(GL_VIEWPORT, viewport);
        glGetIntegerv(GL_SCISSOR_BOX, scissorBox);
        glGetIntegerv(GL_BLEND_SRC_RGB, &blendSrcRgb);
        glGetIntegerv(GL_BLEND_DST_RGB, &blendDstRgb);
        glGetIntegerv(GL_BLEND_SRC_ALPHA, &blendSrcAlpha);
        glGetIntegerv(GL_BLEND_DST_ALPHA, &blendDstAlpha);
        glGetIntegerv(GL_BLEND_EQUATION_RGB, &blendEqRgb);
        glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &blendEqAlpha);
        glGetIntegerv(GL_POLYGON_MODE, polygonMode);
        blend = glIsEnabled(GL_BLEND);
        cull = glIsEnabled(GL_CULL_FACE);
        depth = glIsEnabled(GL_DEPTH_TEST);
        stencil = glIsEnabled(GL_STENCIL_TEST);
        scissor = glIsEnabled(GL_SCISSOR_TEST);
    }
    static void enable(GLenum cap, GLboolean on) { on ? glEnable(cap) : glDisable(cap); }
    void restore() const {
        glUseProgram(GLuint(program));
        glBindTexture(GL_TEXTURE_2D, GLuint(texture));
        glActiveTexture(GLenum(activeTexture));
        glBindVertexArray(GLuint(vertexArray));
        glBindBuffer(GL_ARRAY_BUFFER, GLuint(arrayBuffer));
        glBlendEquationSeparate(GLenum(blendEqRgb), GLenum(blendEqAlpha));
        glBlendFuncSeparate(GLenum(blendSrcRgb), GLenum(blendDstRgb), GLenum(blendSrcAlpha), GLenum(blendDstAlpha));
        enable(GL_BLEND, blend);
        enable(GL_CULL_FACE, cull);
        enable(GL_DEPTH_TEST, depth);
        enable(GL_STENCIL_TEST, stencil);
        enable(GL_SCISSOR_TEST, scissor);
        glPolygonMode(GL_FRONT_AND_BACK, GLenum(polygonMode[0]));
        glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
        glScissor(scissorBox[0], scissorBox[1], scissorBox[2], scissorBox[3]);
    }
};

// A rolling median of the last `n` values (n small: sorting a copy is cheap).
double recentMedian(const std::vector<double>& values, size_t n) {
    std::vector<double> tail(values.end() - long(std::min(n, values.size())), values.end());
    return percentile(tail, 0.5);
}

}  // namespace

struct Overlay::Impl {
    ImGuiContext* context = nullptr;
    bool glfw = false;
    GLuint program = 0, vertexArray = 0, vertexBuffer = 0, indexBuffer = 0, fontTexture = 0;
    GLint projectionID = -1, textureID = -1;
    std::string renderer;
    bool printedLayout = false;
    float windowX = 0, windowY = 0, windowW = 0, windowH = 0;  // as last drawn
    std::map<std::string, std::string> textEdits;  // a text knob's field while it is being typed
    std::map<std::string, std::string> refused;    // why the last value typed was refused

    bool makeGL(std::string& error) {
        GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader, error);
        GLuint fs = vs ? compile(GL_FRAGMENT_SHADER, kFragmentShader, error) : 0;
        if (!vs || !fs) {
            glDeleteShader(vs);
            return false;
        }
        program = glCreateProgram();
        glAttachShader(program, vs);
        glAttachShader(program, fs);
        glLinkProgram(program);
        glDetachShader(program, vs);
        glDetachShader(program, fs);
        glDeleteShader(vs);
        glDeleteShader(fs);
        GLint linked = GL_FALSE;
        glGetProgramiv(program, GL_LINK_STATUS, &linked);
        if (!linked) return error = "the overlay's shader does not link", false;
        projectionID = glGetUniformLocation(program, "ProjMtx");
        textureID = glGetUniformLocation(program, "Texture");

        GLint savedVao = 0, savedBuffer = 0, savedTexture = 0;
        glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &savedVao);
        glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &savedBuffer);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &savedTexture);
        glGenVertexArrays(1, &vertexArray);
        glGenBuffers(1, &vertexBuffer);
        glGenBuffers(1, &indexBuffer);
        glBindVertexArray(vertexArray);
        glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer);  // part of the VAO's state
        glEnableVertexAttribArray(0);
        glEnableVertexAttribArray(1);
        glEnableVertexAttribArray(2);
        glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(ImDrawVert), (void*)offsetof(ImDrawVert, pos));
        glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(ImDrawVert), (void*)offsetof(ImDrawVert, uv));
        glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(ImDrawVert), (void*)offsetof(ImDrawVert, col));

        unsigned char* pixels = nullptr;
        int w = 0, h = 0;
        ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
        glGenTextures(1, &fontTexture);
        glBindTexture(GL_TEXTURE_2D, fontTexture);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        GLint unpack = 0, unpackBuffer = 0;
        glGetIntegerv(GL_UNPACK_ALIGNMENT, &unpack);
        glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &unpackBuffer);
        glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
        glPixelStorei(GL_UNPACK_ALIGNMENT, unpack);
        glBindBuffer(GL_PIXEL_UNPACK_BUFFER, GLuint(unpackBuffer));
        ImGui::GetIO().Fonts->SetTexID((ImTextureID)(intptr_t)fontTexture);

        glBindVertexArray(GLuint(savedVao));
        glBindBuffer(GL_ARRAY_BUFFER, GLuint(savedBuffer));
        glBindTexture(GL_TEXTURE_2D, GLuint(savedTexture));
        const GLubyte* r = glGetString(GL_RENDERER);
        renderer = r ? reinterpret_cast<const char*>(r) : "?";
        return true;
    }

    void render(ImDrawData* data, int width, int height) {
        SavedState saved;
        saved.save();
        glEnable(GL_BLEND);
        glBlendEquation(GL_FUNC_ADD);
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        glDisable(GL_CULL_FACE);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_STENCIL_TEST);
        glEnable(GL_SCISSOR_TEST);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        glViewport(0, 0, width, height);
        // ImGui's pixels, y down, to clip space.
        const float L = data->DisplayPos.x, R = L + data->DisplaySize.x;
        const float T = data->DisplayPos.y, B = T + data->DisplaySize.y;
        const float ortho[16] = {2 / (R - L), 0, 0, 0, 0, 2 / (T - B), 0, 0, 0, 0, -1, 0,
                                 (R + L) / (L - R), (T + B) / (B - T), 0, 1};
        glUseProgram(program);
        glUniform1i(textureID, 0);
        glUniformMatrix4fv(projectionID, 1, GL_FALSE, ortho);
        glBindVertexArray(vertexArray);
        glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer);
        const float sx = data->FramebufferScale.x, sy = data->FramebufferScale.y;
        for (int n = 0; n < data->CmdListsCount; n++) {
            const ImDrawList* list = data->CmdLists[n];
            glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(list->VtxBuffer.Size) * GLsizeiptr(sizeof(ImDrawVert)),
                         list->VtxBuffer.Data, GL_STREAM_DRAW);
            glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(list->IdxBuffer.Size) * GLsizeiptr(sizeof(ImDrawIdx)),
                         list->IdxBuffer.Data, GL_STREAM_DRAW);
            for (const ImDrawCmd& cmd : list->CmdBuffer) {
                if (cmd.UserCallback) {
                    cmd.UserCallback(list, &cmd);
                    continue;
                }
                float x0 = (cmd.ClipRect.x - L) * sx, y0 = (cmd.ClipRect.y - T) * sy;
                float x1 = (cmd.ClipRect.z - L) * sx, y1 = (cmd.ClipRect.w - T) * sy;
                if (x1 <= x0 || y1 <= y0) continue;
                glScissor(int(x0), int(float(height) - y1), int(x1 - x0), int(y1 - y0));  // GL's y goes up
                glBindTexture(GL_TEXTURE_2D, GLuint(intptr_t(cmd.GetTexID())));
                glDrawElementsBaseVertex(GL_TRIANGLES, GLsizei(cmd.ElemCount),
                                         sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT,
                                         (void*)(intptr_t(cmd.IdxOffset * sizeof(ImDrawIdx))), GLint(cmd.VtxOffset));
            }
        }
        saved.restore();
    }

    // One widget for a knob, from its declaration; a change goes to App::set.
    void knobWidget(App& app, const Knob& k) {
        const std::string& value = app.knob(k.name);
        const char* id = k.name.c_str();
        auto set = [&](const std::string& v) {
            std::string error;
            if (app.set(k.name, v, &error)) refused.erase(k.name);
            else refused[k.name] = error;
        };
        double d = 0;
        std::vector<double> xyz;
        switch (k.kind) {
            case Knob::Kind::Flag: {
                bool on = value == "on";
                if (ImGui::Checkbox(id, &on)) set(on ? "on" : "off");
                break;
            }
            case Knob::Kind::Choice: {
                if (ImGui::BeginCombo(id, value.c_str())) {
                    for (const std::string& c : k.choices)
                        if (ImGui::Selectable(c.c_str(), c == value)) set(c);
                    ImGui::EndCombo();
                }
                break;
            }
            case Knob::Kind::Number: {
                parseNumber(value, d);
                // A wide range that starts at 0 or above is easier to use on a log scale.
                bool log = k.min >= 0 && k.max > 1000 * std::max(1.0, k.min);
                ImGuiSliderFlags flags = log ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None;
                if (k.whole) {
                    int v = int(d);
                    if (ImGui::SliderInt(id, &v, int(k.min), int(k.max), "%d", flags)) set(std::to_string(v));
                } else {
                    float v = float(d);
                    if (ImGui::SliderFloat(id, &v, float(k.min), float(k.max), "%.3g", flags)) set(formatNumber(v));
                }
                break;
            }
            case Knob::Kind::Vec3: {
                parseNumberList(value, xyz, 3);
                float v[3] = {float(xyz[0]), float(xyz[1]), float(xyz[2])};
                bool bounded = k.min < k.max;
                float speed = bounded ? float(k.max - k.min) / 200.0f : 0.05f;
                if (ImGui::DragFloat3(id, v, speed, bounded ? float(k.min) : 0.0f, bounded ? float(k.max) : 0.0f, "%.3g"))
                    set(formatNumber(v[0]) + "," + formatNumber(v[1]) + "," + formatNumber(v[2]));
                break;
            }
            case Knob::Kind::Text: {
                std::string& edit = textEdits.try_emplace(k.name, value).first->second;
                char buf[512];
                std::snprintf(buf, sizeof buf, "%s", edit.c_str());
                if (ImGui::InputText(id, buf, sizeof buf, ImGuiInputTextFlags_EnterReturnsTrue)) set(buf);
                edit = buf;
                if (!ImGui::IsItemActive()) edit = value;
                break;
            }
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", k.help.c_str());
        auto it = refused.find(k.name);
        if (it != refused.end()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", it->second.c_str());
    }
};

Overlay::Overlay() : impl_(std::make_unique<Impl>()) {}
Overlay::~Overlay() = default;

bool Overlay::ready() const { return impl_->context != nullptr; }

bool Overlay::init(void* glfwWindow, std::string& error) {
    IMGUI_CHECKVERSION();
    impl_->context = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the same layout every run: nothing saved beside the lesson
    io.LogFilename = nullptr;
    io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;
    ImGui::StyleColorsDark();
    if (glfwWindow) {
        // Input only; ImGui's callbacks chain to any installed before them, and ours to theirs.
        impl_->glfw = ImGui_ImplGlfw_InitForOpenGL(static_cast<GLFWwindow*>(glfwWindow), true);
        if (!impl_->glfw) {
            error = "ImGui's GLFW input does not start";
            shutdown();
            return false;
        }
    }
    if (!impl_->makeGL(error)) {
        shutdown();
        return false;
    }
    return true;
}

void Overlay::shutdown() {
    if (!impl_->context) return;
    glDeleteProgram(impl_->program);
    glDeleteVertexArrays(1, &impl_->vertexArray);
    glDeleteBuffers(1, &impl_->vertexBuffer);
    glDeleteBuffers(1, &impl_->indexBuffer);
    glDeleteTextures(1, &impl_->fontTexture);
    if (impl_->glfw) ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext(impl_->context);
    impl_ = std::make_unique<Impl>();
}

bool Overlay::wantsMouse() const { return impl_->context && ImGui::GetIO().WantCaptureMouse; }
bool Overlay::wantsKeyboard() const { return impl_->context && ImGui::GetIO().WantCaptureKeyboard; }

bool Overlay::covers(double x, double y) const {
    const Impl& i = *impl_;
    return i.context && x >= i.windowX && x < i.windowX + i.windowW && y >= i.windowY && y < i.windowY + i.windowH;
}

void Overlay::draw(App& app, int width, int height, double deltaTime, bool verbose) {
    if (!impl_->context || width <= 0 || height <= 0) return;
    ImGuiIO& io = ImGui::GetIO();
    if (impl_->glfw) {
        ImGui_ImplGlfw_NewFrame();  // window size, framebuffer scale, mouse and keys
    } else {
        io.DisplaySize = ImVec2(float(width), float(height));
        io.DisplayFramebufferScale = ImVec2(1, 1);
    }
    io.DeltaTime = float(deltaTime > 0 ? deltaTime : 1.0 / 60.0);
    ImGui::NewFrame();
    // Where each knob's widget is, printed once (--verbose) when the auto-sized window has
    // settled (it is measured in the first frames), so that a script can click on them.
    const bool printLayout = verbose && !impl_->printedLayout && ImGui::GetFrameCount() >= 3;

    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_Once);
    ImGui::SetNextWindowSize(ImVec2(330, 0), ImGuiCond_Once);
    ImGui::SetNextWindowBgAlpha(0.8f);
    ImGui::Begin(app.title().c_str(), nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::TextUnformatted(impl_->renderer.c_str());
    ImGui::Text("%dx%d, F1 hides this", width, height);

    const std::vector<double>& frames = app.recentFrameMs();
    if (!frames.empty()) {
        std::vector<float> plot(frames.begin(), frames.end());
        char label[64];
        std::snprintf(label, sizeof label, "median %.2f ms", percentile(frames, 0.5));
        ImGui::PlotLines("##frames", plot.data(), int(plot.size()), 0, label, 0.0f, FLT_MAX, ImVec2(310, 50));
    }
    if (ImGui::BeginTable("passes", 3, ImGuiTableFlags_SizingFixedFit)) {
        ImGui::TableSetupColumn("pass");
        ImGui::TableSetupColumn("cpu ms");
        ImGui::TableSetupColumn("gpu ms");
        ImGui::TableHeadersRow();
        for (const PassTimer::PassStats& p : app.passTimer().passes()) {
            // Every pass that ran, the medians over its last 120 frames; one that has not run in
            // the last frames says so (lesson 16's map drawn once, a debug view turned off): its
            // row stays, so the widgets below do not move under the pointer.
            if (p.samples.empty()) continue;
            const bool idle = p.samples.back().frame < app.frameIndex() - 2;
            std::vector<double> cpu, gpu;
            for (size_t i = p.samples.size() > 120 ? p.samples.size() - 120 : 0; i < p.samples.size(); ++i) {
                cpu.push_back(p.samples[i].cpuMs);
                if (p.samples[i].gpuMs >= 0) gpu.push_back(p.samples[i].gpuMs);
            }
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            if (idle) ImGui::Text("%s (idle)", p.name.c_str());
            else ImGui::TextUnformatted(p.name.c_str());
            ImGui::TableNextColumn();
            ImGui::Text("%.3f", recentMedian(cpu, cpu.size()));
            ImGui::TableNextColumn();
            if (gpu.empty()) ImGui::TextUnformatted("-");
            else ImGui::Text("%.3f", recentMedian(gpu, gpu.size()));
        }
        ImGui::EndTable();
    }
    if (!app.knobs().empty()) ImGui::Separator();
    for (const Knob& k : app.knobs()) {
        impl_->knobWidget(app, k);
        if (printLayout) {
            ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
            std::printf("ui: --%s widget at %d,%d %dx%d\n", k.name.c_str(), int(a.x), int(a.y), int(b.x - a.x),
                        int(b.y - a.y));
        }
    }
    for (const auto& [label, text] : app.shownValues()) ImGui::Text("%s: %s", label.c_str(), text.c_str());
    ImVec2 windowPos = ImGui::GetWindowPos(), windowSize = ImGui::GetWindowSize();
    impl_->windowX = windowPos.x, impl_->windowY = windowPos.y, impl_->windowW = windowSize.x, impl_->windowH = windowSize.y;
    if (printLayout) {
        impl_->printedLayout = true;
        ImVec2 p = windowPos, s = windowSize;
        std::printf("ui: window at %d,%d %dx%d\n", int(p.x), int(p.y), int(s.x), int(s.y));
        std::fflush(stdout);
    }
    ImGui::End();
    ImGui::Render();
    impl_->render(ImGui::GetDrawData(), width, height);
}

}  // namespace ogl
