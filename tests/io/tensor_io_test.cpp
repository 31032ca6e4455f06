/// \file
/// \brief A tensor field through the output and the checkpoints: the .vtp array has ParaView's
/// 9 components (3 a + b holds T[a][b], zero beyond the dimension), read back by VTK's reader; a
/// checkpoint stores the d * d component arrays and restores them bitwise, in 1D, 2D and 3D.
#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include "io_test_support.hpp"
#include "seiche/io/checkpoint.hpp"
#include "seiche/io/vtp_writer.hpp"

namespace seiche::io {
namespace {

using testing::same_bits;
using testing::scratch_folder;

/// A store with a scalar b and a tensor M, M's component c of particle p = value(c, p).
ParticleStore tensor_store(int dimension, std::size_t count = 6) {
  ParticleStore store(dimension);
  store.add_set("water");
  std::vector<double> positions(count * dimension);
  for (std::size_t k = 0; k < positions.size(); ++k) positions[k] = 0.25 * k;
  store.append_particles(0, count, positions.data());
  store.add_field("b", FieldType::Scalar);
  const FieldId m = store.add_field("M", FieldType::Tensor);
  for (int c = 0; c < store.component_count(m); ++c)
    for (std::size_t p = 0; p < count; ++p) store.component(m, c)[p] = -1.0 / 3.0 + 10.0 * c + 0.7 * p;
  return store;
}

TEST(TensorOutput, VtpArrayHasNineComponentsRowMajorWithZerosBeyondTheDimension) {
  for (int d = 1; d <= 3; ++d) {
    const ParticleStore store = tensor_store(d);
    const FieldId m = store.find_field("M");
    ASSERT_EQ(store.component_count(m), d * d);
    const std::string path = (scratch_folder() / ("tensor_" + std::to_string(d) + "d.vtp")).string();
    write_vtp(path, store, 0, store.real_count(), {{"M", m}, {"b", store.find_field("b")}}, 1.5);
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    ASSERT_EQ(reader->GetErrorCode(), 0u);
    vtkDataArray* array = reader->GetOutput()->GetPointData()->GetArray("M");
    ASSERT_NE(array, nullptr);
    ASSERT_EQ(array->GetNumberOfComponents(), 9);
    for (std::size_t p = 0; p < store.real_count(); ++p)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          const double expected = a < d && b < d ? store.component(m, a * d + b)[p] : 0.0;
          EXPECT_TRUE(same_bits(array->GetComponent(static_cast<vtkIdType>(p), 3 * a + b), expected))
              << d << "D particle " << p << " [" << a << "][" << b << "]";
        }
  }
}

TEST(TensorCheckpoint, RoundTripThroughTheFileAndRestoreIsBitwise) {
  for (int d = 1; d <= 3; ++d) {
    const ParticleStore original = tensor_store(d);
    const std::string path = (scratch_folder() / "tensor.chk").string();
    write_checkpoint(path, make_checkpoint(original, "h", RunClock{2.0, 0.1, 20, 1}));
    const Checkpoint read = read_checkpoint(path);
    EXPECT_EQ(read.field_components, (std::vector<int>{d, 1, d * d}));
    ParticleStore restored(d);
    restored.add_set("water");
    restored.add_field("b", FieldType::Scalar);
    const FieldId m = restored.add_field("M", FieldType::Tensor);
    restore_checkpoint(read, restored);
    ASSERT_EQ(restored.real_count(), original.real_count());
    for (int c = 0; c < d * d; ++c)
      for (std::size_t p = 0; p < original.real_count(); ++p)
        EXPECT_TRUE(same_bits(restored.component(m, c)[p], original.component(original.find_field("M"), c)[p]))
            << d << "D component " << c << " particle " << p;
  }
}

}  // namespace
}  // namespace seiche::io
