// HDF5 parameter I/O: round trips, the on-disk layout h5py sees, and the load errors.
#include "policy/nn/hdf5_io.h"

#include <H5Cpp.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "policy/nn/adam.h"
#include "policy/nn/layer_norm.h"
#include "policy/nn/linear.h"
#include "policy/nn/mlp.h"
#include "policy/nn/optimizer_io.h"
#include "tests/nn/grad_check.h"

namespace hmloco::nn {
namespace {

using testing::RandomMatrix;

class Hdf5IoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = ::testing::TempDir() + "hmloco_nn_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".h5";
  }
  void TearDown() override { std::remove(path_.c_str()); }

  // Saves module into group "actor" of a fresh file.
  void Save(Module& module) {
    H5::H5File file(path_, H5F_ACC_TRUNC);
    H5::Group group = file.createGroup("actor");
    SaveParameters(group, module);
  }
  // Loads group "actor" into module; returns the error message ("" on success).
  std::string Load(Module& module) {
    H5::H5File file(path_, H5F_ACC_RDONLY);
    try {
      LoadParameters(file.openGroup("actor"), module, path_);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }

  std::string path_;
};

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST_F(Hdf5IoTest, RoundTripGivesIdenticalOutputs) {
  std::mt19937_64 rng_a(1), rng_b(2), rng_x(3);
  Mlp a(6, {16, 8}, 3, "elu", rng_a), b(6, {16, 8}, 3, "elu", rng_b);
  const Matrix x = RandomMatrix(6, 5, rng_x);
  const Matrix ya = a.Forward(x);
  ASSERT_NE(b.Forward(x), ya);
  Save(a);
  EXPECT_EQ(Load(b), "");
  EXPECT_EQ(b.Forward(x), ya);  // bit-identical: stored as the library's double
}

TEST_F(Hdf5IoTest, LayoutIsRowMajorOutByIn) {
  std::mt19937_64 rng(4);
  Sequential seq;
  Linear& lin = seq.Emplace<Linear>(3, 2, rng);  // weight (2 x 3)
  seq.Emplace<LayerNorm>(2);
  Save(seq);
  // Read the raw dataset the way h5py does: dims (out, in), C order.
  H5::H5File file(path_, H5F_ACC_RDONLY);
  H5::DataSet ds = file.openDataSet("/actor/0.weight");
  hsize_t dims[2] = {0, 0};
  ASSERT_EQ(ds.getSpace().getSimpleExtentNdims(), 2);
  ds.getSpace().getSimpleExtentDims(dims);
  EXPECT_EQ(dims[0], 2u);
  EXPECT_EQ(dims[1], 3u);
  EXPECT_EQ(ds.getDataType().getSize(), sizeof(Scalar));
  double raw[6];
  ds.read(raw, H5::PredType::NATIVE_DOUBLE);
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_EQ(raw[i * 3 + j], lin.weight()(i, j));
  }
  H5::DataSet bias = file.openDataSet("/actor/0.bias");
  bias.getSpace().getSimpleExtentDims(dims);
  EXPECT_EQ(dims[0], 2u);
  EXPECT_EQ(dims[1], 1u);
  EXPECT_TRUE(file.nameExists("/actor/1.weight"));  // LayerNorm gain, as torch names it
  const H5::Group group = file.openGroup("actor");
  EXPECT_EQ(ReadIntAttribute(group, "format_version", path_), kParameterFormatVersion);
  EXPECT_EQ(ReadStringAttribute(group, "module_type", path_), "Sequential");
}

TEST_F(Hdf5IoTest, WrongShapeNamesFileDatasetAndShapes) {
  std::mt19937_64 rng(5);
  Mlp saved(4, {8}, 2, "elu", rng), other(4, {6}, 2, "elu", rng);
  const Matrix before = other.linear_layers()[0]->weight();
  Save(saved);
  const std::string error = Load(other);
  EXPECT_TRUE(Contains(error, path_)) << error;
  EXPECT_TRUE(Contains(error, "/actor/0.weight")) << error;
  EXPECT_TRUE(Contains(error, "(8, 4)")) << error;  // found
  EXPECT_TRUE(Contains(error, "expected (6, 4)")) << error;
  EXPECT_EQ(other.linear_layers()[0]->weight(), before);  // nothing half-loaded
}

TEST_F(Hdf5IoTest, NonFiniteValuesAreErrorsNamingTheDatasetAndElement) {
  std::mt19937_64 rng(8);
  Mlp saved(4, {8}, 2, "elu", rng), other(4, {8}, 2, "elu", rng);
  for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    Save(saved);
    {
      H5::H5File file(path_, H5F_ACC_RDWR);
      H5::Group actor = file.openGroup("actor");
      Eigen::MatrixXd w = ReadMatrix<double>(actor, "0.weight", path_);
      w(2, 3) = bad;
      WriteMatrix(actor, "0.weight", w);
    }
    const Matrix before = other.linear_layers()[0]->weight();
    const std::string error = Load(other);
    EXPECT_TRUE(Contains(error, path_)) << error;
    EXPECT_TRUE(Contains(error, "'/actor/0.weight' holds a non-finite value")) << error;
    EXPECT_TRUE(Contains(error, "at (2, 3)")) << error;
    EXPECT_EQ(other.linear_layers()[0]->weight(), before);  // nothing half-loaded
  }
  H5::H5File file(path_, H5F_ACC_TRUNC);
  H5::Group root = file.openGroup("/");
  WriteVector(root, "v", Eigen::VectorXd::Constant(3, std::nan("")));
  try {
    ReadVector<double>(root, "v", path_);
    ADD_FAILURE() << "a NaN vector was read";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), "'/v' holds a non-finite value")) << e.what();
    EXPECT_TRUE(Contains(e.what(), "at [0]")) << e.what();
  }
}

TEST_F(Hdf5IoTest, MissingAndExtraDatasetsAreErrors) {
  std::mt19937_64 rng(6);
  Mlp small(4, {8}, 2, "elu", rng), deep(4, {8, 8}, 2, "elu", rng);
  Save(small);
  std::string error = Load(deep);  // deep has 4.weight / 4.bias, the file does not
  EXPECT_TRUE(Contains(error, "missing dataset '/actor/4.weight'")) << error;
  Save(deep);
  error = Load(small);
  EXPECT_TRUE(Contains(error, "unexpected dataset '/actor/4.")) << error;
  {
    H5::H5File file(path_, H5F_ACC_RDWR);
    file.openGroup("actor").unlink("2.bias");
  }
  error = Load(deep);
  EXPECT_TRUE(Contains(error, "missing dataset '/actor/2.bias'")) << error;
  EXPECT_TRUE(Contains(error, path_)) << error;
  Save(deep);
  {
    H5::H5File file(path_, H5F_ACC_RDWR);
    file.openGroup("actor").removeAttr("format_version");
  }
  error = Load(deep);
  EXPECT_TRUE(Contains(error, "missing attribute 'format_version'")) << error;
}

TEST_F(Hdf5IoTest, MatrixVectorAndAttributeHelpers) {
  Eigen::MatrixXf mf(2, 3);
  mf << 1, 2, 3, 4, 5, 6.5f;
  Eigen::VectorXd vd(4);
  vd << 0.1, 0.2, 0.3, 0.4;
  const std::string long_text(100000, 'y');
  {
    H5::H5File file(path_, H5F_ACC_TRUNC);
    H5::Group g = OpenOrCreateGroup(file, "normalizer");
    WriteMatrix(g, "m", mf);
    WriteVector(g, "mean", vd);
    WriteVector(g, "mean", vd * 2.0);  // replaces
    WriteStringAttribute(g, "config", long_text);
    WriteDoubleAttribute(g, "count", 12.5);
    WriteIntAttribute(g, "iteration", int64_t{1} << 40);
    WriteIntAttribute(g, "iteration", 7);  // replaces
  }
  H5::H5File file(path_, H5F_ACC_RDONLY);
  const H5::Group g = file.openGroup("normalizer");
  EXPECT_EQ(ReadMatrix<double>(g, "m", path_), mf.cast<double>());  // float file -> double
  EXPECT_EQ(ReadVector<double>(g, "mean", path_), vd * 2.0);
  EXPECT_EQ(ReadStringAttribute(g, "config", path_), long_text);
  EXPECT_EQ(ReadDoubleAttribute(g, "count", path_), 12.5);
  EXPECT_EQ(ReadIntAttribute(g, "iteration", path_), 7);
  EXPECT_TRUE(HasAttribute(g, "count"));
  EXPECT_FALSE(HasAttribute(g, "absent"));
  Matrix wrong(3, 2);
  try {
    ReadMatrixInto(g, "m", path_, &wrong);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), "'/normalizer/m' has shape (2, 3), expected (3, 2)"))
        << e.what();
  }
  EXPECT_THROW(ReadVector<double>(g, "m", path_), std::runtime_error);  // 2-D, not a vector
  EXPECT_THROW(ReadMatrix<double>(g, "absent", path_), std::runtime_error);
  EXPECT_THROW(ReadIntAttribute(g, "config", path_), std::runtime_error);  // wrong type
}

TEST_F(Hdf5IoTest, OptimizerStateRoundTripContinuesIdentically) {
  std::mt19937_64 rng(7);
  Linear a(3, 2, rng);
  Linear b = a;
  AdamW opt_a(a.Parameters(), {.lr = 0.05, .weight_decay = 0.01});
  for (int i = 0; i < 3; ++i) {
    a.weight_grad().setRandom();
    a.bias_grad().setRandom();
    opt_a.Step();
  }
  opt_a.set_learning_rate(0.02);
  {
    H5::H5File file(path_, H5F_ACC_TRUNC);
    H5::Group g = file.createGroup("optimizer");
    SaveOptimizerState(g, opt_a);
  }
  b.weight() = a.weight();
  b.bias() = a.bias();
  AdamW opt_b(b.Parameters(), {.lr = 0.05, .weight_decay = 0.01});
  {
    H5::H5File file(path_, H5F_ACC_RDONLY);
    LoadOptimizerState(file.openGroup("optimizer"), opt_b, path_);
  }
  EXPECT_EQ(opt_b.step_count(), 3);
  EXPECT_EQ(opt_b.learning_rate(), 0.02);
  a.weight_grad().setConstant(0.3);
  a.bias_grad().setConstant(-0.2);
  b.weight_grad() = a.weight_grad();
  b.bias_grad() = a.bias_grad();
  opt_a.Step();
  opt_b.Step();
  EXPECT_EQ(a.weight(), b.weight());
  EXPECT_EQ(a.bias(), b.bias());
  // An Adam cannot take AdamW state.
  Adam plain(b.Parameters());
  H5::H5File file(path_, H5F_ACC_RDONLY);
  EXPECT_THROW(LoadOptimizerState(file.openGroup("optimizer"), plain, path_), std::runtime_error);
}

}  // namespace
}  // namespace hmloco::nn
