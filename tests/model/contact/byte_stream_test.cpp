// Tests of model/contact/byte_stream.hpp: values and arrays written and read back, arrays
// aligned in the bytes so that they can be used where they lie, and copied when the bytes
// given are not aligned.
#include "contact/byte_stream.hpp"

#include <gtest/gtest.h>

#include <cstdint>

namespace truckopt {
namespace {

struct Pair {
  double a, b;
};

std::string written() {
  ByteWriter out;
  out.put(std::int32_t{7});  // four bytes: the next array's elements need padding
  out.put(std::vector<Pair>{{1.0, 2.0}, {3.0, 4.0}});
  out.put(std::string("text"));
  out.put(std::vector<double>{5.0});
  return out.bytes();
}

TEST(ByteStream, ArraysStartAlignedFromTheFirstByte) {
  const SharedBytes b = SharedBytes::copy_of(written());
  ByteReader in(b.view);
  std::int32_t n = 0;
  StoredArray<Pair> pairs;
  std::string text;
  StoredArray<double> tail;
  ASSERT_TRUE(in.get(n) && in.get_in_place(pairs) && in.get(text) && in.get_in_place(tail) && in.done());
  EXPECT_EQ(n, 7);
  EXPECT_EQ(text, "text");
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[1].b, 4.0);
  // In place: the elements are the bytes' own.
  EXPECT_GE(reinterpret_cast<const char*>(pairs.data()), b.view.data());
  EXPECT_LT(reinterpret_cast<const char*>(pairs.data()), b.view.data() + b.view.size());
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(pairs.data()) % alignof(Pair), 0u);
  ASSERT_EQ(tail.size(), 1u);
  EXPECT_EQ(tail[0], 5.0);
}

TEST(ByteStream, UnalignedBytesAreCopiedAndReadTheSame) {
  const std::string bytes = written();
  std::string shifted = " " + bytes;  // the same bytes one place off their alignment
  ByteReader in(std::string_view(shifted).substr(1));
  std::int32_t n = 0;
  StoredArray<Pair> pairs;
  ASSERT_TRUE(in.get(n) && in.get_in_place(pairs));
  const char* data = reinterpret_cast<const char*>(pairs.data());
  EXPECT_FALSE(data >= shifted.data() && data < shifted.data() + shifted.size());  // copied
  shifted.assign(shifted.size(), '\0');                                             // and kept
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].a, 1.0);
  EXPECT_EQ(pairs[1].b, 4.0);
}

TEST(ByteStream, CopiesOfAStoredArrayPointAtTheirOwnElements) {
  StoredArray<double> a(std::vector<double>{1.0, 2.0});
  StoredArray<double> b = a;
  EXPECT_NE(a.data(), b.data());
  StoredArray<double> c = std::move(b);
  EXPECT_EQ(c[1], 2.0);
  EXPECT_EQ(b.size(), 0u);  // NOLINT: moved from, and empty
  const double outside[] = {9.0};
  StoredArray<double> view = StoredArray<double>::in_place(outside, 1);
  StoredArray<double> d = view;
  EXPECT_EQ(d.data(), outside);  // a view stays a view
}

TEST(ByteStream, AShortOrOversizedArrayIsRefused) {
  const std::string bytes = written();
  for (std::size_t cut : {std::size_t{3}, std::size_t{10}, bytes.size() - 1}) {
    ByteReader in(std::string_view(bytes).substr(0, cut));
    std::int32_t n = 0;
    StoredArray<Pair> pairs;
    std::string text;
    std::vector<double> tail;
    EXPECT_FALSE(in.get(n) && in.get_in_place(pairs) && in.get(text) && in.get(tail) && in.done()) << cut;
  }
  ByteWriter huge;
  huge.put(std::uint64_t{1} << 60);  // a length no bytes can hold
  ByteReader in(huge.bytes());
  std::vector<double> v;
  EXPECT_FALSE(in.get(v));
}

}  // namespace
}  // namespace truckopt
