/* What libskinforge exports. The library is built with hidden visibility
 * (CMakeLists.txt), so only what its public headers declare between
 * SF_API_BEGIN and SF_API_END is callable from outside: the functions of
 * include/skinforge/, all prefixed sf_ (docs/library.md, "API and ABI"). */
#ifndef SF_API_H
#define SF_API_H

#ifdef __cplusplus
#define SF_API_BEGIN _Pragma("GCC visibility push(default)") extern "C" {
#define SF_API_END } _Pragma("GCC visibility pop")
#else
#define SF_API_BEGIN _Pragma("GCC visibility push(default)")
#define SF_API_END _Pragma("GCC visibility pop")
#endif

#endif
