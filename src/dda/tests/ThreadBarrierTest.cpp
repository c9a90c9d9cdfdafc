// The barrier between the stages of one parallel region: no thread passes it before every
// thread has written what it wrote before it, with more threads than cores too.
#include "dda/Threads.hpp"

#include <gtest/gtest.h>

#include <vector>

TEST(ThreadBarrier, EveryThreadSeesEveryWriteBeforeTheBarrier)
{
    const int saved = dda::threadCount();
    for (int T : {2, 3, 5})
    {
        dda::setThreadCount(T);
        dda::ThreadBarrier barrier;
        const int rounds = 2000;
        std::vector<long> slot(T, 0), seen(T, 0);
        std::vector<int> threadsRun(T, 0);
        dda::runOnThreads([&](int t, int Tr)
        {
            threadsRun[t] = Tr;
            long wrong = 0;
            for (int r = 1; r <= rounds; ++r)
            {
                slot[t] = long(r)*(t + 1);   // stage 1: each its own slot
                barrier.wait(Tr);
                long sum = 0;                 // stage 2: every slot of this round
                for (int u = 0; u < Tr; ++u) sum += slot[u];
                wrong += sum != long(r)*Tr*(Tr + 1)/2;
                barrier.wait(Tr);             // (no slot rewritten before all have read)
            }
            seen[t] = wrong;
        });
        if (threadsRun[0] != T) continue;   // the pool busy elsewhere: ran on one thread
        for (int t = 0; t < T; ++t) EXPECT_EQ(seen[t], 0) << "thread " << t << " of " << T;
    }
    dda::setThreadCount(saved);
}
