// FuzzInput: reads typed values from the fuzzer's bytes; past the end every read returns 0, so a
// target never reads out of bounds and short inputs are still meaningful.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace polycube_fuzz
{

class FuzzInput
{
public:
  FuzzInput(const std::uint8_t* data, size_t size)
    : data(data), size(size)
  {
  }
  /// Bytes not read yet.
  size_t Remaining() const { return this->size - this->offset; }
  std::uint8_t Byte()
  {
    return this->offset < this->size ? this->data[this->offset++] : 0;
  }
  std::uint16_t Short() { return static_cast<std::uint16_t>(this->Byte() | (this->Byte() << 8)); }
  /// Eight raw bytes as a double: any bit pattern, NaN and infinities included.
  double RawDouble()
  {
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i)
    {
      bits |= static_cast<std::uint64_t>(this->Byte()) << (8 * i);
    }
    double value;
    std::memcpy(&value, &bits, sizeof(value));
    return value;
  }

private:
  const std::uint8_t* data;
  size_t size;
  size_t offset = 0;
};

} // namespace polycube_fuzz
