// Named passes of a frame (DESIGN §7), each timed on the CPU (steady clock) and on the GPU
// (GL_TIME_ELAPSED queries read back a few frames later, so the pipeline never stalls).
// With neither --stats nor --benchmark a pass costs nothing: no query, no clock.
// A pass the scene does not need is simply not opened, so it never shows in the stats.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace ogl {

class PassTimer {
public:
    struct Sample {
        int frame = 0;
        double cpuMs = 0;
        double gpuMs = -1;  // -1 until the query's result is in, or when the driver's was impossible
        double startMs = 0;  // steady clock at begin
        double fragments = -1;  // samples that passed (GL_SAMPLES_PASSED), when the pass counts them
    };
    struct PassStats {
        std::string name;
        std::vector<Sample> samples;
    };

    ~PassTimer();
    void enable(bool on) { enabled_ = on; }
    bool enabled() const { return enabled_; }
    // Whether this frame's passes get GPU timer queries (their CPU times are always taken).
    void timeGpuThisFrame(bool on) { gpuThisFrame_ = on; }

    void beginFrame(int frame);
    // countFragments: also count the samples the pass's draws produce (GL_SAMPLES_PASSED).
    void begin(const char* name, bool countFragments = false);
    void end();
    // Collects the GPU results that are ready; with wait, all of them (at the end of a run).
    void collect(bool wait);

    const std::vector<PassStats>& passes() const { return passes_; }
    // The passes that ran in `frame`, with their times: "scene 0.120/0.340 ms, text ..." (cpu/gpu).
    std::string describeFrame(int frame) const;
    // True once every pass of `frame` has its GPU time.
    bool frameComplete(int frame) const;
    // GPU times a driver reported that exceed the wall time they could have taken (seen on
    // llvmpipe for the first frame); they are dropped.
    int rejectedGpuTimes() const { return rejected_; }

private:
    struct Pending {
        unsigned int query;
        size_t pass, sample;
        unsigned int samplesQuery;  // 0 when the pass does not count fragments
    };
    // A query object keeps the target it was first used with: one pool for each.
    unsigned int takeQuery(std::vector<unsigned int>& pool);
    bool enabled_ = false;
    bool gpuThisFrame_ = true;
    int rejected_ = 0;
    int frame_ = 0;
    int open_ = -1;  // index into passes_ of the pass now open, -1 if none
    bool openCounts_ = false;
    bool openTimed_ = false;  // the open pass has a GPU time query
    double openStart_ = 0;
    std::vector<PassStats> passes_;
    std::vector<Pending> pending_;
    std::vector<unsigned int> freeQueries_, freeSampleQueries_;
};

// Opens a pass for its scope: `auto pass = app.pass("scene");`.
class Pass {
public:
    Pass(PassTimer* timer, const char* name, bool countFragments = false)
        : timer_(timer && timer->enabled() ? timer : nullptr) {
        if (timer_) timer_->begin(name, countFragments);
    }
    ~Pass() {
        if (timer_) timer_->end();
    }
    Pass(Pass&& other) noexcept : timer_(other.timer_) { other.timer_ = nullptr; }
    Pass(const Pass&) = delete;
    Pass& operator=(const Pass&) = delete;

private:
    PassTimer* timer_;
};

// Median (p = 0.5), 95th percentile (p = 0.95) etc. of values, by nearest rank; 0 when empty.
double percentile(std::vector<double> values, double p);

}  // namespace ogl
