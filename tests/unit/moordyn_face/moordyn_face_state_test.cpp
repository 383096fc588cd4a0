// MoorDyn face: the state calls restore bit-identically. A run stopped at t, its state saved
// (Serialize, SaveState, Save), continued, then restored and continued again with the same
// inputs gives the same forces to the bit (memcmp); a foreign, corrupted or truncated record
// is refused and leaves the system as it was.
#include <cstdio>
#include <cstring>
#include <fstream>

#include "moordyn_face_fixture.hpp"

namespace cabledyn::moordyn_test {
namespace {

constexpr double kDt = 0.1;

TEST(MoorDynFaceState, SerializeThenDeserializeContinuesBitIdentically) {
  SystemGuard system(kLinesDeck);
  ASSERT_NE(system.get(), nullptr);
  const std::vector<double> x0 = init_lines(system.get());
  double t = 0.0;
  run_surge(system.get(), x0, t, kDt, 3);
  std::size_t size = 0;
  ASSERT_EQ(MoorDyn_Serialize(system.get(), &size, nullptr), MOORDYN_SUCCESS);
  ASSERT_EQ(size % 8, 0u);
  std::vector<uint64_t> data(size / 8);
  ASSERT_EQ(MoorDyn_Serialize(system.get(), nullptr, data.data()), MOORDYN_SUCCESS);
  const double t_saved = t;
  const std::vector<double> first = run_surge(system.get(), x0, t, kDt, 3);
  ASSERT_EQ(MoorDyn_Deserialize(system.get(), data.data()), MOORDYN_SUCCESS);
  t = t_saved;
  const std::vector<double> again = run_surge(system.get(), x0, t, kDt, 3);
  ASSERT_EQ(first.size(), again.size());
  EXPECT_EQ(std::memcmp(first.data(), again.data(), first.size() * sizeof(double)), 0);
}

TEST(MoorDynFaceState, SaveStateAndSaveFilesRestoreBitIdentically) {
  SystemGuard system(kLinesDeck);
  ASSERT_NE(system.get(), nullptr);
  const std::vector<double> x0 = init_lines(system.get());
  double t = 0.0;
  run_surge(system.get(), x0, t, kDt, 2);
  const std::string state = testing::TempDir() + "moordyn_face_state.bin";
  const std::string whole = testing::TempDir() + "moordyn_face_save.bin";
  ASSERT_EQ(MoorDyn_SaveState(system.get(), state.c_str()), MOORDYN_SUCCESS);
  ASSERT_EQ(MoorDyn_Save(system.get(), whole.c_str()), MOORDYN_SUCCESS);
  const double t_saved = t;
  const std::vector<double> first = run_surge(system.get(), x0, t, kDt, 2);
  for (const std::string* file : {&state, &whole}) {
    ASSERT_EQ(file == &state ? MoorDyn_LoadState(system.get(), file->c_str()) : MoorDyn_Load(system.get(), file->c_str()),
              MOORDYN_SUCCESS);
    t = t_saved;
    const std::vector<double> again = run_surge(system.get(), x0, t, kDt, 2);
    EXPECT_EQ(std::memcmp(first.data(), again.data(), first.size() * sizeof(double)), 0) << *file;
  }
  std::remove(state.c_str());
  std::remove(whole.c_str());
}

TEST(MoorDynFaceState, ForeignCorruptedAndTruncatedRecordsAreRefusedAndChangeNothing) {
  SystemGuard lines(kLinesDeck), pendulum(kPendulumDeck);
  ASSERT_NE(lines.get(), nullptr);
  ASSERT_NE(pendulum.get(), nullptr);
  const std::vector<double> x0 = init_lines(lines.get());
  ASSERT_EQ(MoorDyn_Init_NoIC(pendulum.get(), nullptr, nullptr), MOORDYN_SUCCESS);
  double t = 0.0;
  run_surge(lines.get(), x0, t, kDt, 1);
  std::size_t size = 0;
  MoorDyn_Serialize(lines.get(), &size, nullptr);
  std::vector<uint64_t> good(size / 8);
  MoorDyn_Serialize(lines.get(), nullptr, good.data());

  std::size_t pendulum_size = 0;
  MoorDyn_Serialize(pendulum.get(), &pendulum_size, nullptr);
  std::vector<uint64_t> foreign(pendulum_size / 8);
  MoorDyn_Serialize(pendulum.get(), nullptr, foreign.data());
  std::vector<uint64_t> corrupted = good;
  corrupted[corrupted.size() / 2] ^= 1u;  // one bit inside the record
  std::vector<uint64_t> wrong_length = good;
  wrong_length[0] -= 8;  // states a shorter record
  std::vector<uint64_t> garbage(good.size(), 0x0123456789abcdefull);

  const std::vector<double> before = run_surge(lines.get(), x0, t, 0.0, 1);  // dt 0: the forces only
  for (const auto* data : {&foreign, &corrupted, &wrong_length, &garbage})
    EXPECT_EQ(MoorDyn_Deserialize(lines.get(), data->data()), MOORDYN_INVALID_VALUE);
  const std::vector<double> after = run_surge(lines.get(), x0, t, 0.0, 1);
  EXPECT_EQ(std::memcmp(before.data(), after.data(), before.size() * sizeof(double)), 0);

  const std::string truncated = testing::TempDir() + "moordyn_face_truncated.bin";
  ASSERT_EQ(MoorDyn_SaveState(lines.get(), truncated.c_str()), MOORDYN_SUCCESS);
  {
    std::ifstream in(truncated, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream out(truncated, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size() - 9));
  }
  EXPECT_EQ(MoorDyn_LoadState(lines.get(), truncated.c_str()), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(MoorDyn_LoadState(lines.get(), (truncated + ".absent").c_str()), MOORDYN_INVALID_INPUT_FILE);
  std::remove(truncated.c_str());
}

}  // namespace
}  // namespace cabledyn::moordyn_test
