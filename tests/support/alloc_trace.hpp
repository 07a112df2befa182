#pragma once
// Per-thread allocation tracer for the allocation-counting build of the
// flight process (syncarm-fsw-alloccount, tests/soak/README.md). Built on the
// process-wide counter (alloc_counter.hpp) as its observer.
//
// syncarm_alloc_trace_arm(), called by the FSW's I/O thread right after the
// executive's start(): lists the threads alive then (/proc/self/task: the
// I/O thread, the executive's, Cyclone's), proves on the calling thread that
// a malloc and an operator new are both seen (the probe; then its counts are
// zeroed), and from then on counts every allocation per thread (threads born
// later get a slot at their first allocation) and keeps each distinct call
// stack (12 return addresses, from backtrace()) with its count in a fixed
// table. Nothing on the allocation path allocates: fixed tables, one
// spin lock for a new stack, backtrace() preloaded at arm.
//
// SIGUSR1 (installed at arm) opens the steady window: the counts at that
// moment are kept, and the report also prints what came after it.
//
// syncarm_alloc_trace_report(): stops counting and prints to stderr, one
// line each ("syncarm-alloc: " first):
//   probe malloc=<0|1> new=<0|1>
//   thread <tid> <name at report> <io|at-arm|later> <count>
//   site <count> <tid> <frame> <- <frame> ...   (innermost first, the
//        tracer's and the allocator's own frames left out; a frame is
//        module+0xoffset [symbol+0xoff], symbol = dladdr's: exported only)
//   marked                                      (after a SIGUSR1; then:)
//   steady-thread <tid> <count since the mark>
//   steady-site <count since the mark> <tid> <frame> <- ...  (non-zero only)
//   sites <kept> dropped <allocations whose stack found no free entry>
//   end
// Functions with C linkage: fsw/app/fsw_main.cpp declares them itself in its
// SYNCARM_ALLOC_TRACE block (fsw/ does not include tests/).

extern "C" {
void syncarm_alloc_trace_arm() noexcept;
void syncarm_alloc_trace_report() noexcept;
}
