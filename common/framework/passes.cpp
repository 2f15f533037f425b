#include "passes.hpp"

#include <GL/glew.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace ogl {

static double nowMs() {
    using namespace std::chrono;
    return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

PassTimer::~PassTimer() {
    // The context may already be gone; the App deletes the queries through collect(true) first.
}

// GL_TIME_ELAPSED and GL_SAMPLES_PASSED queries: always in GL 3.3; on the web timer queries only
// with EXT_disjoint_timer_query_webgl2 (without it a pass has no GPU time), fragment counts never.
static bool gpuTimersAvailable() {
#ifdef __EMSCRIPTEN__
    static const bool available = web::hasExtension("EXT_disjoint_timer_query_webgl2");
    return available;
#else
    return true;
#endif
}
static bool fragmentCountsAvailable() {
#ifdef __EMSCRIPTEN__
    return false;
#else
    return true;
#endif
}

void PassTimer::beginFrame(int frame) {
    frame_ = frame;
    if (enabled_) collect(false);
}

unsigned int PassTimer::takeQuery(std::vector<unsigned int>& pool) {
    GLuint query;
    if (pool.empty()) {
        glGenQueries(1, &query);
    } else {
        query = pool.back();
        pool.pop_back();
    }
    return query;
}

void PassTimer::begin(const char* name, bool countFragments) {
    if (open_ >= 0) end();  // passes do not nest: GL_TIME_ELAPSED queries cannot
    size_t index = 0;
    while (index < passes_.size() && passes_[index].name != name) ++index;
    if (index == passes_.size()) passes_.push_back({name, {}});
    open_ = int(index);
    openCounts_ = countFragments;
    Sample s;
    s.frame = frame_;
    s.startMs = nowMs();
    passes_[index].samples.push_back(s);
    openTimed_ = gpuThisFrame_ && gpuTimersAvailable();
    openCounts_ = openCounts_ && openTimed_ && fragmentCountsAvailable();
    if (openTimed_) {
        GLuint query = takeQuery(freeQueries_), samples = openCounts_ ? takeQuery(freeSampleQueries_) : 0;
        pending_.push_back({query, index, passes_[index].samples.size() - 1, samples});
        glBeginQuery(GL_TIME_ELAPSED, query);
        if (samples) glBeginQuery(GL_SAMPLES_PASSED, samples);
    }
    openStart_ = nowMs();
}

void PassTimer::end() {
    if (open_ < 0) return;
    if (openTimed_) glEndQuery(GL_TIME_ELAPSED);
    if (openCounts_) glEndQuery(GL_SAMPLES_PASSED);
    passes_[size_t(open_)].samples.back().cpuMs = nowMs() - openStart_;
    open_ = -1;
}

void PassTimer::collect(bool wait) {
    if (open_ >= 0) end();
    size_t kept = 0;
    for (size_t i = 0; i < pending_.size(); ++i) {
        Pending& p = pending_[i];
        GLint available = GL_FALSE;
        if (!wait) glGetQueryObjectiv(p.query, GL_QUERY_RESULT_AVAILABLE, &available);
        if (wait || available) {
            GLuint64 ns = 0;
            glGetQueryObjectui64v(p.query, GL_QUERY_RESULT, &ns);
            Sample& s = passes_[p.pass].samples[p.sample];
            double ms = double(ns) / 1e6;
            if (ms <= nowMs() - s.startMs + 1.0) s.gpuMs = ms;
            else ++rejected_;
            freeQueries_.push_back(p.query);
            if (p.samplesQuery) {  // ready with the time query: both ended at the same point
                GLuint64 passed = 0;
                glGetQueryObjectui64v(p.samplesQuery, GL_QUERY_RESULT, &passed);
                s.fragments = double(passed);
                freeSampleQueries_.push_back(p.samplesQuery);
            }
        } else {
            pending_[kept++] = p;
        }
    }
    pending_.resize(kept);
    if (wait) {
        for (std::vector<unsigned int>* pool : {&freeQueries_, &freeSampleQueries_}) {
            if (!pool->empty()) glDeleteQueries(GLsizei(pool->size()), pool->data());
            pool->clear();
        }
    }
}

bool PassTimer::frameComplete(int frame) const {
    for (const Pending& p : pending_)
        if (passes_[p.pass].samples[p.sample].frame == frame) return false;
    return true;
}

std::string PassTimer::describeFrame(int frame) const {
    std::string out;
    char buf[160];
    for (const PassStats& p : passes_)
        for (const Sample& s : p.samples)
            if (s.frame == frame) {
                if (s.gpuMs >= 0)
                    std::snprintf(buf, sizeof buf, "%s%s %.3f/%.3f ms", out.empty() ? "" : ", ", p.name.c_str(),
                                  s.cpuMs, s.gpuMs);
                else
                    std::snprintf(buf, sizeof buf, "%s%s %.3f/- ms", out.empty() ? "" : ", ", p.name.c_str(), s.cpuMs);
                out += buf;
            }
    return out.empty() ? "no passes" : out;
}

double percentile(std::vector<double> values, double p) {
    if (values.empty()) return 0;
    std::sort(values.begin(), values.end());
    size_t rank = size_t(std::ceil(p * double(values.size())));
    return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
}

}  // namespace ogl
