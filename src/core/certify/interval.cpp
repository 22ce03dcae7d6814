#include "interval.hpp"

#include <cfloat>

namespace hexaglide::detail {
namespace {

/// An empty volatile asm statement that reads and writes v in its register: v is what it is
/// at this point of the program.
inline void fence(double& v) {
#if defined(__x86_64__) || defined(__i386__)
  asm volatile("" : "+x"(v));
#elif defined(__aarch64__)
  asm volatile("" : "+w"(v));
#else
  asm volatile("" : "+m"(v));
#endif
}

}  // namespace

double sqrt_upward(double v) {
  // The fences make v and the root values that exist here, so that the square root is
  // computed between them, in the mode the caller set.
  fence(v);
  double root = std::sqrt(v);
  fence(root);
  return root;
}

bool interval_rounding_is_sound() {
  // volatile: the compiler must compute these at run time, in the current mode.
  volatile double one = 1.0, tiny = 0x1p-60, three = 3.0, smallest_normal = DBL_MIN;
  const double sum = one + tiny;        // upward: the next double after 1
  const double negative = -one - tiny;  // upward: -1 itself
  const double third = one / three;     // upward: above the nearest double of 1/3
  volatile double subnormal = smallest_normal / 4.0;
  const bool upward = sum > 1.0 && negative == -1.0 && third > 0x1.5555555555555p-2;
  // sqrt(3) = 1.7320508075688772935...: its nearest double 0x1.bb67ae8584caap+0 is below it.
  const bool root_upward = sqrt_upward(three) > 0x1.bb67ae8584caap+0;
  const bool no_flush_to_zero = subnormal != 0.0;
  const bool no_denormals_are_zero = subnormal * 4.0 == smallest_normal;
  return upward && root_upward && no_flush_to_zero && no_denormals_are_zero;
}

}  // namespace hexaglide::detail
