#pragma once
// Byte-level decoding of C3D numbers for the three processor types of the c3d.org specification
// (parameter header byte 4): 84 Intel (little-endian IEEE), 85 DEC (little-endian integers, VAX
// F-floating point), 86 SGI/MIPS (big-endian IEEE).
#include <cstdint>
#include <cstring>

namespace kp::c3d {

enum class Processor : uint8_t { Intel = 84, Dec = 85, Mips = 86 };

inline uint16_t u16(const unsigned char* p, Processor proc) {
  return proc == Processor::Mips ? uint16_t((p[0] << 8) | p[1]) : uint16_t(p[0] | (p[1] << 8));
}
inline int16_t i16(const unsigned char* p, Processor proc) {
  return int16_t(u16(p, proc));
}

inline float f32(const unsigned char* p, Processor proc) {
  unsigned char b[4];
  if (proc == Processor::Mips) {
    b[0] = p[3], b[1] = p[2], b[2] = p[1], b[3] = p[0];
  } else if (proc == Processor::Dec) {
    // VAX F: the two 16-bit halves are swapped relative to IEEE, the exponent bias is 128 rather
    // than 127 and the mantissa is 0.1f rather than 1.f, so the IEEE reading is 4x the value. An
    // exponent of zero is zero.
    if ((p[1] & 0x7f) == 0 && (p[0] & 0x80) == 0) return 0.0f;
    b[0] = p[2], b[1] = p[3], b[2] = p[0], b[3] = p[1];
    float v;
    std::memcpy(&v, b, 4);
    return v * 0.25f;
  } else {
    b[0] = p[0], b[1] = p[1], b[2] = p[2], b[3] = p[3];
  }
  float v;
  std::memcpy(&v, b, 4);
  return v;
}

inline void put_u16(unsigned char* p, uint16_t v) {
  p[0] = uint8_t(v), p[1] = uint8_t(v >> 8);
}
inline void put_f32(unsigned char* p, float v) {
  std::memcpy(p, &v, 4);
}  // Intel, little-endian

}  // namespace kp::c3d
