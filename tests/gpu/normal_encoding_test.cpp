// The two G-buffer normal encodings (lib/packing.glsl): octahedral with 16 bits a coordinate (default)
// and the seed's n * 0.5 + 0.5 in 8 bits a component (--normal-encoding seed) decode to the same normals:
// the default scene, lit and in the normal view, differs by less than one code value on average. (What the
// finer rounding buys shows on smooth metals: docs/FIDELITY.md, NormalTangentTest.)
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/camera.h"
#include "scene/default_scene.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"

namespace salamander::test {
namespace {

class NormalEncodingTest : public GpuTest {
 protected:
  static constexpr VkExtent2D kExtent{256, 144};

  void SetUp() override {
    GpuTest::SetUp();
    scene_ = scene::makeDefaultScene();
    render_ = prepareRender(context(), scene_, scene::makeProceduralSky(glm::normalize(glm::vec3(0.4f, 0.6f, 0.5f))),
                            kExtent, VK_FORMAT_R8G8B8A8_SRGB);
    ASSERT_TRUE(render_.session);
    camera_ = renderer::fromSceneCamera(scene_.cameras.front(), scene_.bounds);
  }
  void TearDown() override {
    render_ = {};
    GpuTest::TearDown();
  }

  output::ReadbackImage renderWith(bool octahedral, std::uint32_t debugView) {
    renderer::RenderSettings settings;
    settings.exposureEv = -2.0f;
    settings.octahedralNormals = octahedral;
    settings.debugView = debugView;
    return render_.session->render(2, camera_, settings);
  }

  // Mean |a - b| per channel in 1/255.
  static double meanDifference(const output::ReadbackImage& a, const output::ReadbackImage& b) {
    double sum = 0.0;
    for (std::size_t index = 0; index < a.rgba8.size(); ++index) {
      if (index % 4 != 3) sum += std::abs(int(a.rgba8[index]) - int(b.rgba8[index]));
    }
    return sum / (double(a.width) * a.height * 3.0);
  }

  scene::CpuScene scene_;
  TestRender render_;
  renderer::CameraState camera_;
};

TEST_F(NormalEncodingTest, BothEncodingsGiveTheSameImage) {
  for (std::uint32_t view : {shared::kViewFinal, shared::kViewNormal}) {
    SCOPED_TRACE(view);
    const output::ReadbackImage octahedral = renderWith(true, view);
    const output::ReadbackImage seed = renderWith(false, view);
    ASSERT_EQ(octahedral.rgba8.size(), seed.rgba8.size());
    const double difference = meanDifference(octahedral, seed);
    std::printf("view %u: mean |octahedral - seed| %.4f / 255\n", view, difference);
    EXPECT_LT(difference, 1.0);
  }
}

}  // namespace
}  // namespace salamander::test
