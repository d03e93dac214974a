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
#include "policy/nn/conv2d.h"
#include "policy/nn/conv_transpose2d.h"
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
  H5::DataSet bias = file.openDataSet("/actor/0.bias");  // (out,), as torch's state_dict
  ASSERT_EQ(bias.getSpace().getSimpleExtentNdims(), 1);
  bias.getSpace().getSimpleExtentDims(dims);
  EXPECT_EQ(dims[0], 2u);
  EXPECT_TRUE(file.nameExists("/actor/1.weight"));  // LayerNorm gain, as torch names it
  const H5::Group group = file.openGroup("actor");
  EXPECT_EQ(ReadIntAttribute(group, "format_version", path_), kParameterFormatVersion);
  EXPECT_EQ(ReadStringAttribute(group, "module_type", path_), "Sequential");
}

// The rank and dims of dataset `path` in the saved file.
std::vector<hsize_t> DatasetDims(const std::string& file_name, const std::string& path) {
  H5::H5File file(file_name, H5F_ACC_RDONLY);
  const H5::DataSpace space = file.openDataSet(path).getSpace();
  std::vector<hsize_t> dims(static_cast<size_t>(space.getSimpleExtentNdims()));
  space.getSimpleExtentDims(dims.data());
  return dims;
}

Conv2dOptions SmallConv(int stride) {
  Conv2dOptions o;
  o.in_channels = 2;
  o.out_channels = 3;
  o.height = 8;
  o.width = 6;
  o.kernel = 3;
  o.stride = stride;
  o.padding = 1;
  return o;
}

TEST_F(Hdf5IoTest, ConvolutionsAreStoredInTorchShapesWithTheirSettings) {
  std::mt19937_64 rng(11);
  Sequential a, b;
  a.Emplace<Conv2d>(SmallConv(2), rng);
  ConvTranspose2dOptions t;
  t.in_channels = 3;
  t.out_channels = 2;
  t.out_height = 8;
  t.out_width = 6;
  a.Emplace<ConvTranspose2d>(t, rng);
  b.Emplace<Conv2d>(SmallConv(2), rng);
  b.Emplace<ConvTranspose2d>(t, rng);
  Save(a);
  EXPECT_EQ(DatasetDims(path_, "/actor/0.weight"), (std::vector<hsize_t>{3, 2, 3, 3}));  // (C_out, C_in, k, k)
  EXPECT_EQ(DatasetDims(path_, "/actor/0.bias"), (std::vector<hsize_t>{3}));
  EXPECT_EQ(DatasetDims(path_, "/actor/1.weight"), (std::vector<hsize_t>{3, 2, 3, 3}));  // (C_in, C_out, k, k)
  {
    H5::H5File file(path_, H5F_ACC_RDONLY);
    const H5::DataSet w = file.openDataSet("/actor/0.weight");
    EXPECT_EQ(ReadIntAttribute(w, "stride", path_), 2);
    EXPECT_EQ(ReadIntAttribute(w, "padding", path_), 1);
    EXPECT_EQ(ReadIntAttribute(w, "kernel_size", path_), 3);
    EXPECT_EQ(ReadIntAttribute(file.openDataSet("/actor/1.weight"), "output_padding_height", path_),
              1);
  }
  EXPECT_EQ(Load(b), "");
  std::mt19937_64 rng_x(12);
  const Matrix x = RandomMatrix(2 * 8 * 6, 3, rng_x);
  EXPECT_EQ(b.Forward(x), a.Forward(x));
}

TEST_F(Hdf5IoTest, AnotherConvolutionStrideIsAnErrorNamingTheDataset) {
  std::mt19937_64 rng(13);
  Sequential saved, other;
  saved.Emplace<Conv2d>(SmallConv(1), rng);
  other.Emplace<Conv2d>(SmallConv(2), rng);  // the same tensor shapes
  Save(saved);
  const std::string error = Load(other);
  EXPECT_TRUE(Contains(error, path_)) << error;
  EXPECT_TRUE(Contains(error, "'/actor/0.weight' was written by a layer with stride = 1")) << error;
  EXPECT_TRUE(Contains(error, "has 2")) << error;
}

// format_version 1 files (every shipped policy before version 2) hold each parameter in its matrix
// shape: a bias (out, 1), a convolution weight (C_out, C_in*k*k), and no settings.
TEST_F(Hdf5IoTest, FormatVersion1MatrixShapesStillLoad) {
  std::mt19937_64 rng(14);
  Sequential a, b;
  a.Emplace<Conv2d>(SmallConv(2), rng);
  a.Emplace<Linear>(3 * 4 * 3, 5, rng);
  b.Emplace<Conv2d>(SmallConv(2), rng);
  b.Emplace<Linear>(3 * 4 * 3, 5, rng);
  {
    H5::H5File file(path_, H5F_ACC_TRUNC);
    H5::Group group = file.createGroup("actor");
    for (const Param& p : a.Parameters()) WriteMatrix(group, p.name, *p.value);
    WriteIntAttribute(group, "format_version", 1);
    WriteStringAttribute(group, "module_type", "Sequential");
  }
  EXPECT_EQ(DatasetDims(path_, "/actor/0.bias"), (std::vector<hsize_t>{3, 1}));
  EXPECT_EQ(Load(b), "");
  std::mt19937_64 rng_x(15);
  const Matrix x = RandomMatrix(2 * 8 * 6, 2, rng_x);
  EXPECT_EQ(b.Forward(x), a.Forward(x));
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
