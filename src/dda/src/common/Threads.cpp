// The pool of Threads.hpp: T - 1 workers wait on a condition variable for a new generation
// of work, run their share, count themselves done; the caller runs share 0 and waits for the
// count. A short spin before each wait keeps the hand-over cheap between consecutive regions
// without burning a core while the library is idle; the stages inside one region are
// separated by a ThreadBarrier (a spin, then a sleep), not by a hand-over each.

#include "dda/Threads.hpp"
#include "dda/Error.hpp"

#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <cctype>
#include <condition_variable>
#include <cstdlib>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace dda {

namespace {

inline void pause()
{
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

constexpr int workerSpins = 3000;

class Pool
{
public:
    ~Pool()
    {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            stop_ = true;
            ++generation_;
        }
        wake_.notify_all();
        for (std::thread& w : workers_) w.join();
    }

    void run(void (*body)(void*, int, int), void* context, int T, bool pin)
    {
        while (static_cast<int>(workers_.size()) < T - 1)
        {
            const int t = static_cast<int>(workers_.size()) + 1;
            errors_.resize(t + 1);
            workers_.emplace_back([this, t] { work(t); });
            // (a new thread has its creator's mask: a pinned caller's single core)
            workerCore_.push_back(callerPinned_ ? inherited : wholeMask);
        }
        bind(pin, T);
        errors_.assign(T, nullptr);
        {
            std::lock_guard<std::mutex> lock(mutex_);
            body_ = body;
            context_ = context;
            T_ = T;
            pending_.store(T - 1, std::memory_order_relaxed);
            generation_.fetch_add(1, std::memory_order_release);
        }
        wake_.notify_all();
        share(0);
        for (int spin = 0; pending_.load(std::memory_order_acquire) != 0; ++spin)
        {
            if (spin < 4000) continue;
            std::unique_lock<std::mutex> lock(mutex_);
            done_.wait(lock, [this] { return pending_.load(std::memory_order_acquire) == 0; });
        }
        for (std::exception_ptr& e : errors_)
            if (e) std::rethrow_exception(e);
    }

    bool pinned() const { return callerPinned_; }

private:
    static void setMask(pthread_t thread, const cpu_set_t& mask)
    {
        // (a refusal, e.g. by a container's policy, leaves the thread where it was: only the
        // speed depends on it)
        pthread_setaffinity_np(thread, sizeof(cpu_set_t), &mask);
    }

    static cpu_set_t onlyCore(int cpu)
    {
        cpu_set_t one;
        CPU_ZERO(&one);
        CPU_SET(cpu, &one);
        return one;
    }

    // Thread t on the t-th core of the process's mask, when pinning is asked for and the mask
    // has T cores; else every thread back on the whole mask. Only changes are applied.
    void bind(bool pin, int T)
    {
        if (!maskRead_)
        {
            CPU_ZERO(&mask_);
            if (sched_getaffinity(0, sizeof(cpu_set_t), &mask_) == 0)
                for (int c = 0; c < CPU_SETSIZE; ++c)
                    if (CPU_ISSET(c, &mask_)) cores_.push_back(c);
            maskRead_ = true;
        }
        const bool want = pin && T > 1 && static_cast<int>(cores_.size()) >= T;
        if (want)
        {
            if (!callerPinned_ || !pthread_equal(caller_, pthread_self()))
            {
                caller_ = pthread_self();
                setMask(caller_, onlyCore(cores_[0]));
                callerPinned_ = true;
            }
            for (int t = 1; t < T; ++t)
            {
                if (workerCore_[t - 1] == cores_[t]) continue;
                setMask(workers_[t - 1].native_handle(), onlyCore(cores_[t]));
                workerCore_[t - 1] = cores_[t];
            }
        }
        else
        {
            if (callerPinned_ && pthread_equal(caller_, pthread_self()))
            {
                setMask(caller_, mask_);
                callerPinned_ = false;
            }
            for (std::size_t w = 0; w < workers_.size(); ++w)
            {
                if (workerCore_[w] == wholeMask) continue;
                setMask(workers_[w].native_handle(), mask_);
                workerCore_[w] = wholeMask;
            }
        }
    }

    void share(int t)
    {
        try { body_(context_, t, T_); }
        catch (...) { errors_[t] = std::current_exception(); }
    }

    void work(int t)
    {
        // (0: a worker created now takes the next generation it finds; any older one had
        // T <= t, since worker t did not exist then, and is skipped)
        unsigned long seen = 0;
        for (;;)
        {
            // Spin about 85 us (workerSpins pauses of ~30 ns: 28 ns measured on the Xeon VM)
            // before sleeping: longer than what an application does on one thread between
            // most of its steps (ddaSolver: 90,000 instructions a step on average, 30 - 45 us,
            // most of them at the guard's checks; OpenFOAM's time loop, the energy row), so
            // that the worker is not put to sleep and woken with a system call at every step,
            // and short enough that an idle library hardly holds a core another process wants.
            for (int spin = 0; spin < workerSpins; ++spin)
            {
                if (generation_.load(std::memory_order_acquire) != seen) break;
                pause();
            }
            // the generation and its work read together, under the lock: a worker that
            // skipped a generation (t >= its T) must not mix it with the next one's
            void (*body)(void*, int, int);
            void* context;
            int T;
            {
                std::unique_lock<std::mutex> lock(mutex_);
                wake_.wait(lock, [&] { return generation_.load() != seen; });
                seen = generation_.load();
                if (stop_) return;
                body = body_;
                context = context_;
                T = T_;
            }
            if (t >= T) continue;   // not needed for this generation
            try { body(context, t, T); }
            catch (...) { errors_[t] = std::current_exception(); }
            if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1)
            {
                std::lock_guard<std::mutex> lock(mutex_);
                done_.notify_one();
            }
        }
    }

    std::vector<std::thread> workers_;
    //! per worker: the core it is pinned to, or
    static constexpr int wholeMask = -1, inherited = -2;
    std::vector<int> workerCore_;
    cpu_set_t mask_;                 // the process's, at the first parallel loop
    std::vector<int> cores_;         // its cores, in increasing order
    bool maskRead_ = false;
    pthread_t caller_{};             // the thread pinned as thread 0
    bool callerPinned_ = false;
    std::vector<std::exception_ptr> errors_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    std::atomic<unsigned long> generation_{0};
    std::atomic<int> pending_{0};
    bool stop_ = false;
    void (*body_)(void*, int, int) = nullptr;
    void* context_ = nullptr;
    int T_ = 1;
};

std::atomic<int> threads_{0};        // 0: not yet set (defaultThreadCount at first use)
std::atomic<int> pinning_{-1};       // -1: not yet set (defaultThreadPinning at first use)
std::atomic<bool> pinned_{false};    // the last loop on several threads
std::mutex poolMutex_;               // one caller at a time runs the pool
thread_local bool insidePool_ = false;

Pool& pool()
{
    static Pool p;
    return p;
}

//! text (all of the environment variable's value, or its first entry) as an integer in
//! [1, largest]; else a dda::Error naming the variable, its value and what it sets
long positiveInteger(const char* variable, const std::string& value, const std::string& text,
                     long largest, const char* meaning)
{
    std::size_t used = 0;
    long n = 0;
    try { n = std::stol(text, &used); } catch (...) { used = 0; }
    if (used == 0 || used != text.size() || n < 1 || n > largest)
    {
        std::ostringstream os;
        os << "dda threads: environment variable " << variable << " = '" << value
           << "' is not a positive integer (" << meaning << ")";
        throw Error(os.str());
    }
    return n;
}

} // namespace

int defaultThreadCount()
{
    const char* env = std::getenv("OMP_NUM_THREADS");
    if (env && *env)
    {
        // its first entry (OpenMP reads "4,2" as 4 at the outer level)
        const std::string value(env);
        return static_cast<int>(positiveInteger("OMP_NUM_THREADS", value,
                                                value.substr(0, value.find(',')), 4096,
                                                "the number of threads"));
    }
    cpu_set_t mask;
    CPU_ZERO(&mask);
    if (sched_getaffinity(0, sizeof(cpu_set_t), &mask) == 0 && CPU_COUNT(&mask) > 0)
        return CPU_COUNT(&mask);
    const unsigned cores = std::thread::hardware_concurrency();
    return cores > 0 ? static_cast<int>(cores) : 1;
}

bool defaultThreadPinning()
{
    const char* env = std::getenv("OMP_PROC_BIND");
    if (!env || !*env) return false;
    std::string value(env);
    std::string word;
    for (char c : value.substr(0, value.find(',')))
        word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (word == "false") return false;
    if (word == "true" || word == "close" || word == "spread" || word == "master"
     || word == "primary") return true;
    std::ostringstream os;
    os << "dda threads: environment variable OMP_PROC_BIND = '" << value
       << "' is not one of false, true, close, spread, master, primary (whether threads are "
          "pinned to cores)";
    throw Error(os.str());
}

void setThreadPinning(bool pin)
{
    pinning_.store(pin ? 1 : 0);
}

bool threadsPinned()
{
    return pinned_.load();
}

namespace {

bool threadPinning()
{
    int pin = pinning_.load();
    if (pin < 0)
    {
        pin = defaultThreadPinning() ? 1 : 0;
        int unset = -1;
        if (!pinning_.compare_exchange_strong(unset, pin)) pin = unset;
    }
    return pin == 1;
}

} // namespace

namespace {

std::atomic<std::size_t> discsPerThread_{0};   // 0: not read yet

} // namespace

std::size_t defaultDiscsPerThread()
{
    const char* env = std::getenv("DDA_DISCS_PER_THREAD");
    if (!env || !*env) return measuredDiscsPerThread;
    const std::string value(env);
    return std::size_t(positiveInteger("DDA_DISCS_PER_THREAD", value, value,
                                       std::numeric_limits<long>::max(),
                                       "the fewest discs per thread of a step"));
}

std::size_t discsPerThread()
{
    std::size_t n = discsPerThread_.load(std::memory_order_relaxed);
    if (n > 0) return n;
    n = defaultDiscsPerThread();
    std::size_t unset = 0;
    if (!discsPerThread_.compare_exchange_strong(unset, n)) n = unset;
    return n;
}

void setDiscsPerThread(std::size_t n)
{
    if (n < 1) throw Error("dda threads: the fewest discs per thread of a step must be >= 1, got 0");
    discsPerThread_.store(n);
}

int threadCount()
{
    int T = threads_.load();
    if (T == 0)
    {
        T = defaultThreadCount();
        int unset = 0;
        if (!threads_.compare_exchange_strong(unset, T)) T = unset;
    }
    return T;
}

void setThreadCount(int T)
{
    if (T < 1)
    {
        std::ostringstream os;
        os << "dda threads: the number of threads must be >= 1, got " << T;
        throw Error(os.str());
    }
    threads_.store(T);
}

void ThreadBarrier::wait(int T)
{
    if (T <= 1) return;
    const unsigned g = generation_.load(std::memory_order_acquire);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) == T - 1)
    {
        arrived_.store(0, std::memory_order_relaxed);
        {
            std::lock_guard<std::mutex> lock(mutex_);   // (a sleeper checks under it)
            generation_.fetch_add(1, std::memory_order_release);
        }
        wake_.notify_all();
        return;
    }
    // The stages of a step are microseconds apart: spin a little. A thread that the machine
    // has descheduled (more threads than free cores) is then waited for asleep, not by
    // holding the core it needs.
    for (int spin = 0; spin < 1000; ++spin)
    {
        if (generation_.load(std::memory_order_acquire) != g) return;
        pause();
    }
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait(lock, [&] { return generation_.load(std::memory_order_acquire) != g; });
}

void detail::runOnThreads(void (*body)(void*, int, int), void* context, int T)
{
    if (T == 1 || insidePool_) { body(context, 0, 1); return; }
    std::unique_lock<std::mutex> lock(poolMutex_, std::try_to_lock);
    if (!lock.owns_lock()) { body(context, 0, 1); return; }
    insidePool_ = true;
    struct Leave { ~Leave() { insidePool_ = false; } } leave;
    pool().run(body, context, T, threadPinning());
    pinned_.store(pool().pinned());
}

} // namespace dda
