#pragma once
// Whether the tests (and so the executable under test, built in the same tree) run under AddressSanitizer:
// its shadow memory makes RSS meaningless and an address-space limit (ulimit -v) unusable. g++ says
// __SANITIZE_ADDRESS__, clang (the sanitizer suite's compiler) __has_feature(address_sanitizer).
namespace sideslip::testing {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kUnderAsan = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kUnderAsan = true;
#else
inline constexpr bool kUnderAsan = false;
#endif
#else
inline constexpr bool kUnderAsan = false;
#endif

}  // namespace sideslip::testing
