/* nutate — NT_API marks what the library exports.
 *
 * The library is compiled with -fvisibility=hidden (CMakeLists.txt): a function or object is
 * visible outside libnutate.so only when its public declaration carries NT_API, so the shared
 * library's dynamic symbol table is the public API and nothing else. Every declaration in
 * include/nutate/ carries it; scripts/check-headers (run by the test suite) says where one
 * does not, and `scripts/check-headers --fix` adds it.
 * Owner: the core module. Threads: macros only. */
#ifndef NUTATE_EXPORT_H
#define NUTATE_EXPORT_H

#if defined(_WIN32) || defined(__CYGWIN__)
#if defined(NUTATE_BUILDING_SHARED)
#define NT_API __declspec(dllexport)
#elif defined(NUTATE_SHARED)
#define NT_API __declspec(dllimport)
#else
#define NT_API
#endif
#elif defined(__GNUC__) || defined(__clang__)
#define NT_API __attribute__((visibility("default")))
#else
#define NT_API
#endif

#endif
