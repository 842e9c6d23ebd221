// render::Framebuffer resolves into a colour texture the app samples (its 3D view): the texture holds what was
// drawn, the same as read(), and a resize keeps it valid.
#include "render/framebuffer.h"

#include <gtest/gtest.h>

#include <vector>

#include "render/context.h"

namespace mm::render {
namespace {

TEST(FramebufferTexture, ResolvedTextureHoldsTheDrawnColour) {
  auto ctx = createContext({Backend::kOffscreen, 64, 64, 1, "test", false});
  ASSERT_TRUE(ctx) << ctx.error().what();
  Framebuffer fb;
  for (const auto& [w, h] : {std::pair{40, 24}, std::pair{33, 17}}) {
    ASSERT_TRUE(fb.resize(w, h, 4));
    ASSERT_NE(fb.texture(), 0u);
    fb.bind();
    glClearColor(0.2f, 0.6f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    fb.resolve();
    std::vector<unsigned char> texel(static_cast<size_t>(w * h * 4));
    glBindTexture(GL_TEXTURE_2D, fb.texture());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel.data());
    glBindTexture(GL_TEXTURE_2D, 0);
    EXPECT_NEAR(texel[0], 51, 1);
    EXPECT_NEAR(texel[1], 153, 1);
    EXPECT_NEAR(texel[2], 255, 1);
    Image read;
    ASSERT_TRUE(fb.read(read));
    ASSERT_EQ(read.width, w);
    ASSERT_EQ(read.height, h);
    const Rgb c = read.get(w / 2, h / 2);
    EXPECT_EQ(c.r, texel[0]);
    EXPECT_EQ(c.g, texel[1]);
    EXPECT_EQ(c.b, texel[2]);
  }
}

}  // namespace
}  // namespace mm::render
