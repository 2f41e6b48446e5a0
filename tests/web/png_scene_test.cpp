// The page's PNG chunk reader (src/web/png_scene.cpp), built for the host: the scene of an orientlab
// PNG as the desktop reads it, and every malformed file refused with what is wrong and where.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>

#include "image/image.hpp"
#include "web/png_scene.hpp"

namespace {

const std::string kSignature("\x89PNG\r\n\x1a\n", 8);

// CRC-32 bit by bit (ISO 3309), not the table the reader uses.
std::uint32_t crc_bitwise(const std::string& bytes) {
  std::uint32_t c = 0xffffffffu;
  for (const char ch : bytes) {
    c ^= static_cast<unsigned char>(ch);
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return ~c;
}

std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

// One chunk: length, type, data, CRC of type and data (ISO/IEC 15948 §5.3).
std::string chunk(const std::string& type, const std::string& data) {
  return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc_bitwise(type + data));
}

std::string text_chunk(const std::string& keyword, const std::string& text) {
  return chunk("tEXt", keyword + std::string(1, '\0') + text);
}

const std::string kIhdr = chunk("IHDR", be32(1) + be32(1) + std::string("\x08\x06\x00\x00\x00", 5));
const std::string kIdat = chunk("IDAT", "not decoded");  // the reader never looks inside the image
const std::string kIend = chunk("IEND", "");
const std::string kScene = R"({"format": "orientlab-scene", "version": 1})";

std::string png(const std::string& chunks) { return kSignature + kIhdr + chunks + kIend; }

std::string message_of(const std::string& bytes) {
  try {
    (void)web::png_scene_text(bytes);
  } catch (const web::PngError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PngScene, ReadsTheSceneChunkWhereverItIs) {
  EXPECT_EQ(web::png_scene_text(png(text_chunk("orientlab:scene", kScene) + kIdat)), kScene);
  EXPECT_EQ(web::png_scene_text(png(kIdat + text_chunk("orientlab:scene", kScene))), kScene);
}

TEST(PngScene, OtherTextChunksAreSkippedAndTheFirstSceneIsTaken) {
  const std::string bytes = png(text_chunk("Software", "orientlab") + text_chunk("orientlab:scenery", "no") +
                                text_chunk("orientlab:scene", kScene) + text_chunk("orientlab:scene", "second"));
  EXPECT_EQ(web::png_scene_text(bytes), kScene);
}

TEST(PngScene, AnEmptySceneTextIsGivenAsItIs) {  // (the scene parser says what is wrong with it)
  EXPECT_EQ(web::png_scene_text(png(text_chunk("orientlab:scene", ""))), "");
}

TEST(PngScene, AFileWithoutTheSignatureIsNotAPng) {
  EXPECT_FALSE(web::looks_like_png(""));
  EXPECT_FALSE(web::looks_like_png(kScene));
  EXPECT_FALSE(web::looks_like_png(kSignature.substr(0, 7)));
  EXPECT_TRUE(web::looks_like_png(kSignature));
  EXPECT_EQ(message_of(kScene), "not a PNG (no PNG signature)");
}

TEST(PngScene, APngWithoutASceneSaysSo) {
  EXPECT_EQ(message_of(png(kIdat)), "has no embedded scene (orientlab:scene): it was not written by orientlab");
}

TEST(PngScene, EveryCutOfAGoodFileIsRefusedSayingWhere) {
  const std::string good = png(text_chunk("orientlab:scene", kScene) + kIdat);
  for (std::size_t size = kSignature.size(); size < good.size(); ++size) {
    const std::string message = message_of(good.substr(0, size));
    EXPECT_TRUE(message.find("ends inside a chunk header") != std::string::npos ||
                message.find("runs past the end of the file") != std::string::npos)
        << size << " bytes: " << message;
    EXPECT_NE(message.find("(byte "), std::string::npos) << message;
  }
}

TEST(PngScene, AFileEndingWithoutIendIsRefused) {
  const std::string bytes = kSignature + kIhdr + text_chunk("orientlab:scene", kScene);
  EXPECT_EQ(message_of(bytes), "the PNG ends inside a chunk header, before IEND (byte " +
                                   std::to_string(bytes.size()) + ")");
}

TEST(PngScene, AWrongCrcAnywhereIsRefusedNamingTheChunksByte) {
  const std::string scene = text_chunk("orientlab:scene", kScene);
  const std::string good = png(scene + kIdat);
  const std::size_t scene_at = kSignature.size() + kIhdr.size();
  for (const std::size_t flipped : {scene_at + 8, scene_at + scene.size() - 1, good.size() - 1}) {
    std::string bad = good;
    bad[flipped] = static_cast<char>(bad[flipped] ^ 0x01);
    const std::string message = message_of(bad);
    EXPECT_NE(message.find("a chunk's CRC is wrong (byte "), std::string::npos) << flipped << ": " << message;
  }
  std::string bad = good;
  bad[kSignature.size() + 4] = 'i';  // IHDR → iHDR: the type is under the CRC too
  EXPECT_EQ(message_of(bad), "a chunk's CRC is wrong (byte 8)");
}

TEST(PngScene, HostileLengthsAreCheckedAgainstTheBytesLeft) {
  for (const std::uint32_t length : {0xffffffffu, 0x80000000u, 0x7ffffff4u, 100u}) {
    const std::string bytes = kSignature + be32(length) + "tEXt" + std::string(64, 'x');
    EXPECT_EQ(message_of(bytes), "a chunk runs past the end of the file (byte 8)") << length;
  }
  // A length that ends exactly at the end of the file leaves no room for the CRC.
  const std::string body = "orientlab:scene" + std::string(1, '\0') + kScene;
  const std::string no_crc = kSignature + be32(static_cast<std::uint32_t>(body.size())) + "tEXt" + body;
  EXPECT_EQ(message_of(no_crc), "a chunk runs past the end of the file (byte 8)");
}

TEST(PngScene, AnOrientlabPngGivesTheSceneTheDesktopReads) {
  std::ifstream in(ORIENTLAB_GOLDEN_DIR "/euler_XYZ_30_20_10.png", std::ios::binary);
  ASSERT_TRUE(in) << "tests/golden/euler_XYZ_30_20_10.png";
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const image::Png desktop = image::read_png(ORIENTLAB_GOLDEN_DIR "/euler_XYZ_30_20_10.png");
  ASSERT_TRUE(desktop.scene_json.has_value());
  EXPECT_EQ(web::png_scene_text(bytes), *desktop.scene_json);
}

}  // namespace
