#include "classify/handle_classifier.h"

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>

namespace gbc {

namespace {

constexpr int kFormat = 1;
constexpr const char* kFormatKey = "gbc_handle_model_format";
constexpr const char* kVersionKey = "gbc_handle_model_version";
constexpr const char* kNetworkKey = "ann_mlp";

void check_code(const PartCode& code, const TwoPartExample& e) {
  if (!code.allFinite()) {
    std::ostringstream msg;
    msg << "HandleClassifier::train: example " << e.category << "/" << e.variant
        << " has a non-finite code: " << code.transpose();
    throw std::invalid_argument(msg.str());
  }
}

// 0..n-1 in a fixed-seed Fisher-Yates order, with our own index draws from std::mt19937_64
// (whose sequence the standard fixes; std::shuffle's use of it is not portable).
std::vector<size_t> seeded_order(size_t n, std::uint64_t seed) {
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t{0});
  std::mt19937_64 rng(seed);
  for (size_t i = n; i > 1; --i) std::swap(order[i - 1], order[static_cast<size_t>(rng() % i)]);
  return order;
}

void put_row(cv::Mat& m, int row, const PartCode& a, const PartCode& b) {
  for (int i = 0; i < kPartCodeSize; ++i) {
    m.at<float>(row, i) = static_cast<float>(a(i));
    m.at<float>(row, kPartCodeSize + i) = static_cast<float>(b(i));
  }
}

}  // namespace

struct HandleClassifier::Impl {
  cv::Ptr<cv::ml::ANN_MLP> network;
  std::string version;
};

HandleClassifier HandleClassifier::train(const std::vector<TwoPartExample>& examples,
                                         const HandleClassifierOptions& options) {
  if (examples.empty()) throw std::invalid_argument("HandleClassifier::train: no examples");
  if (options.hidden_units < 1 || !(options.learning_rate > 0.0) || !(options.momentum >= 0.0) ||
      options.max_epochs < 1 || !(options.epsilon >= 0.0)) {
    std::ostringstream msg;
    msg << "HandleClassifier::train: options out of range (hidden_units " << options.hidden_units
        << " >= 1, learning_rate " << options.learning_rate << " > 0, momentum " << options.momentum
        << " >= 0, max_epochs " << options.max_epochs << " >= 1, epsilon " << options.epsilon << " >= 0)";
    throw std::invalid_argument(msg.str());
  }
  const int n = static_cast<int>(examples.size());
  cv::Mat samples(2 * n, kPairCodeSize, CV_32F);
  cv::Mat responses(2 * n, 1, CV_32F);
  // The rows in an order drawn from the seed: OpenCV's back-propagation visits them from a
  // generator of its own with a fixed state, so the seed acts through the order alone.
  const std::vector<size_t> order = seeded_order(examples.size(), options.seed);
  for (int i = 0; i < n; ++i) {
    const TwoPartExample& e = examples[order[static_cast<size_t>(i)]];
    check_code(e.first, e);
    check_code(e.second, e);
    if (e.grasped != 0 && e.grasped != 1) {
      throw std::invalid_argument("HandleClassifier::train: example " + e.category + "/" +
                                  std::to_string(e.variant) + " has grasped = " + std::to_string(e.grasped) +
                                  " (must be 0 or 1)");
    }
    // Both orders of every pair (thesis 3.6.3 trains on pairs; the issue asks for both orders).
    put_row(samples, 2 * i, e.first, e.second);
    responses.at<float>(2 * i, 0) = e.grasped == 0 ? 1.0f : -1.0f;
    put_row(samples, 2 * i + 1, e.second, e.first);
    responses.at<float>(2 * i + 1, 0) = e.grasped == 1 ? 1.0f : -1.0f;
  }
  cv::Ptr<cv::ml::ANN_MLP> net = cv::ml::ANN_MLP::create();
  cv::Mat layers = (cv::Mat_<int>(3, 1) << kPairCodeSize, options.hidden_units, 1);
  net->setLayerSizes(layers);
  net->setActivationFunction(cv::ml::ANN_MLP::SIGMOID_SYM, 1.0, 1.0);
  net->setTrainMethod(cv::ml::ANN_MLP::BACKPROP, options.learning_rate, options.momentum);
  net->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, options.max_epochs,
                                        options.epsilon));
  // OpenCV 4.6 draws the weights and the sample order from ANN_MLP's own fixed generator; theRNG
  // is set for versions that use it (HandleClassifierOptions::seed).
  cv::theRNG().state = options.seed;
  net->train(cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, responses));
  if (!net->isTrained()) throw std::runtime_error("HandleClassifier::train: OpenCV did not train the network");
  auto impl = std::make_shared<Impl>();
  impl->network = net;
  std::ostringstream version;
  version << "handle-mlp/" << kFormat << " 16-" << options.hidden_units << "-1 seed=" << options.seed
          << " examples=" << n << " epochs=" << options.max_epochs;
  impl->version = version.str();
  return HandleClassifier(std::move(impl));
}

HandleClassifier HandleClassifier::load(const std::string& path) {
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("HandleClassifier::load: cannot parse '" + path + "': " + e.what());
  }
  if (!fs.isOpened()) throw std::runtime_error("HandleClassifier::load: cannot open '" + path + "'");
  const cv::FileNode format = fs[kFormatKey];
  if (format.empty()) {
    throw std::runtime_error("HandleClassifier::load: '" + path + "' is not a gbc handle model (no " +
                             std::string(kFormatKey) + ")");
  }
  if (static_cast<int>(format) != kFormat) {
    throw std::runtime_error("HandleClassifier::load: '" + path + "' has model format " +
                             std::to_string(static_cast<int>(format)) + ", this build reads " +
                             std::to_string(kFormat));
  }
  auto impl = std::make_shared<Impl>();
  impl->version = static_cast<std::string>(fs[kVersionKey]);
  impl->network = cv::ml::ANN_MLP::create();
  impl->network->read(fs[kNetworkKey]);
  if (!impl->network->isTrained() || impl->network->getLayerSizes().total() != 3) {
    throw std::runtime_error("HandleClassifier::load: '" + path + "' holds no trained 3-layer network");
  }
  return HandleClassifier(std::move(impl));
}

void HandleClassifier::save(const std::string& path) const {
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::WRITE);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("HandleClassifier::save: cannot write '" + path + "': " + e.what());
  }
  if (!fs.isOpened()) throw std::runtime_error("HandleClassifier::save: cannot write '" + path + "'");
  fs << kFormatKey << kFormat;
  fs << kVersionKey << impl_->version;
  fs << kNetworkKey << "{";
  impl_->network->write(fs);
  fs << "}";
  fs.release();
}

const std::string& HandleClassifier::version() const { return impl_->version; }

double HandleClassifier::output(const Eigen::Ref<const PartCode>& first,
                                const Eigen::Ref<const PartCode>& second) const {
  cv::Mat in(1, kPairCodeSize, CV_32F);
  put_row(in, 0, first, second);
  cv::Mat out;
  impl_->network->predict(in, out);
  return static_cast<double>(out.at<float>(0, 0));
}

double HandleClassifier::preference(const Eigen::Ref<const PartCode>& a, const Eigen::Ref<const PartCode>& b) const {
  cv::Mat in(2, kPairCodeSize, CV_32F);
  put_row(in, 0, a, b);
  put_row(in, 1, b, a);
  cv::Mat out;
  impl_->network->predict(in, out);
  return 0.5 * (static_cast<double>(out.at<float>(0, 0)) - static_cast<double>(out.at<float>(1, 0)));
}

double HandleClassifier::match_preference(const Eigen::Ref<const PartCode>& a,
                                          const Eigen::Ref<const PartCode>& b) const {
  const double larger = std::max(a.segment<3>(kCodeA1).maxCoeff(), b.segment<3>(kCodeA1).maxCoeff());
  // code_parts gives sizes in (0, 1]; anything else is left as it is for preference().
  if (!(larger > 0.0) || !std::isfinite(larger)) return preference(a, b);
  PartCode first = a, second = b;
  first.segment<3>(kCodeA1) /= larger;
  second.segment<3>(kCodeA1) /= larger;
  return preference(first, second);
}

int HandleClassifier::predict(const TwoPartExample& example) const {
  return preference(example.first, example.second) > 0.0 ? 0 : 1;
}

HandleChoice HandleClassifier::choose(const Eigen::Ref<const Eigen::MatrixXd>& codes) const {
  if (codes.rows() != kPartCodeSize || codes.cols() < 1) {
    throw std::invalid_argument("HandleClassifier::choose: codes must be 8 x S with S >= 1, got " +
                                std::to_string(codes.rows()) + " x " + std::to_string(codes.cols()));
  }
  const int s = static_cast<int>(codes.cols());
  HandleChoice choice;
  choice.model_version = impl_->version;
  // All pairwise match preferences (S is small: a handful of parts).
  Eigen::MatrixXd pref = Eigen::MatrixXd::Zero(s, s);
  for (int i = 0; i < s; ++i) {
    for (int j = i + 1; j < s; ++j) {
      pref(i, j) = match_preference(codes.col(i), codes.col(j));
      pref(j, i) = -pref(i, j);
    }
  }
  // Per-part score: mean over the other parts of (1 + preference) / 2, clamped to [0, 1].
  choice.scores.assign(static_cast<size_t>(s), 1.0);
  if (s > 1) {
    for (int i = 0; i < s; ++i) {
      double sum = 0.0;
      for (int j = 0; j < s; ++j) {
        if (j != i) sum += std::clamp(0.5 * (1.0 + pref(i, j)), 0.0, 1.0);
      }
      choice.scores[static_cast<size_t>(i)] = sum / (s - 1);
    }
  }
  // Tournament of thesis 3.6.3: the winner of each comparison meets the next part.
  int winner = 0;
  for (int j = 1; j < s; ++j) {
    TournamentMatch m;
    m.a = winner;
    m.b = j;
    m.winner = pref(winner, j) >= 0.0 ? winner : j;
    m.margin = std::abs(pref(winner, j));
    choice.matches.push_back(m);
    winner = m.winner;
  }
  choice.handle = winner;
  return choice;
}

double classification_accuracy(const HandleClassifier& classifier, const std::vector<TwoPartExample>& examples) {
  if (examples.empty()) return 0.0;
  int right = 0;
  for (const TwoPartExample& e : examples) right += classifier.predict(e) == e.grasped ? 1 : 0;
  return static_cast<double>(right) / static_cast<double>(examples.size());
}

CrossValidationResult cross_validate(const std::vector<TwoPartExample>& examples, int folds,
                                     const HandleClassifierOptions& options) {
  if (folds < 2 || static_cast<int>(examples.size()) < folds) {
    throw std::invalid_argument("cross_validate: need folds >= 2 and at least as many examples, got folds = " +
                                std::to_string(folds) + ", examples = " + std::to_string(examples.size()));
  }
  const std::vector<size_t> order = seeded_order(examples.size(), options.seed);
  CrossValidationResult result;
  result.folds = folds;
  for (int f = 0; f < folds; ++f) {
    std::vector<TwoPartExample> train, test;
    for (size_t k = 0; k < order.size(); ++k) {
      (static_cast<int>(k % static_cast<size_t>(folds)) == f ? test : train).push_back(examples[order[k]]);
    }
    const HandleClassifier c = HandleClassifier::train(train, options);
    result.train_accuracy.push_back(classification_accuracy(c, train));
    result.test_accuracy.push_back(classification_accuracy(c, test));
    for (const TwoPartExample& e : test) {
      if (c.predict(e) != e.grasped) result.misclassified.push_back(e.category + "/" + std::to_string(e.variant));
    }
  }
  result.mean_train_accuracy =
      std::accumulate(result.train_accuracy.begin(), result.train_accuracy.end(), 0.0) / folds;
  result.mean_test_accuracy = std::accumulate(result.test_accuracy.begin(), result.test_accuracy.end(), 0.0) / folds;
  return result;
}

}  // namespace gbc
