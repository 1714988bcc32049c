#pragma once
// This process's memory as Linux reports it (/proc/self/status): the resident set and its peak
// (VmHWM). The peak can be reset to the current resident set (/proc/self/clear_refs, "5"; Linux
// 4.0 and later), so one method's peak is measured in the process that runs it: freed heap is
// handed back first (malloc_trim), reset, run the method, read the peak.

namespace diaphane::bench {

class ProcessMemory {
public:
    /// VmRSS, bytes (0 where /proc is unreadable).
    static double residentBytes();
    /// VmHWM, bytes: the peak resident set since the start or the last resetPeak().
    static double peakBytes();
    /// Returns freed heap to the system and resets the peak to the current resident set; false
    /// where the kernel does not allow it (the peak then covers the whole run so far).
    static bool resetPeak();
};

}  // namespace diaphane::bench
