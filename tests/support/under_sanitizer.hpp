#pragma once
// Whether this test build runs under AddressSanitizer: g++ says __SANITIZE_ADDRESS__, clang (the
// sanitizer suite's compiler) __has_feature(address_sanitizer). Tests of memory figures (shadow memory
// and the quarantine make RSS meaningless) and long end-to-end runs the Release tree checks skip there.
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
