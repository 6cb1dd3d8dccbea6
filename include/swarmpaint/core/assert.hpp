#pragma once
// The project's one assert macro. It stays on in release builds: a broken
// invariant in the simulation must stop the program with a message, not paint
// garbage. Use it for programming errors only; bad user input is reported
// through swarmpaint::InputError.

#include <cstdio>
#include <cstdlib>

#define SP_ASSERT(cond, msg)                                                            \
    do {                                                                                \
        if (!(cond)) {                                                                  \
            std::fprintf(stderr, "swarmpaint: internal error: %s (%s) at %s:%d\n", msg, \
                         #cond, __FILE__, __LINE__);                                    \
            std::abort();                                                               \
        }                                                                               \
    } while (false)
