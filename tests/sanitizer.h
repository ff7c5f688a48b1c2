#pragma once
// Whether this test binary is built with AddressSanitizer (the CI's asan
// stage: cmake/aerobulletSanitizers.cmake). GCC defines __SANITIZE_ADDRESS__,
// clang answers __has_feature(address_sanitizer).
namespace test_build {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif
#else
inline constexpr bool kAddressSanitizer = false;
#endif

}  // namespace test_build
