// gbc train: compute the classifier's training features, cross-validate and write the model.
#include <cstdio>
#include <fstream>
#include <iostream>

#include "classify/handle_classifier.h"
#include "classify/training_features.h"
#include "command_line.h"
#include "exit_status.h"
#include "subcommands.h"

namespace gbc::cli {

int run_train(const std::vector<std::string>& args) {
  CommandLine cmd("gbc train [--seed S] [--out MODEL.yml] [--features FEATURES.csv] [--regenerate] "
                  "[--ground-truth] [--variants N] [--folds K] [--threads T]",
                  "Trains the handle classifier (thesis 3.6): the 12 two-part training archetypes x N "
                  "variants are generated, segmented (Chen & Georganas) and fitted with superquadrics; each "
                  "part is coded by (e1, e2, a1, a2, a3, kx, ky, gamma); a 16-5-1 perceptron is trained by "
                  "back-propagation on both orders of every pair. Prints K-fold cross-validation (mean "
                  "train and test accuracy) and writes the model trained on every example.\n"
                  "With --features, an existing file is read instead of regenerating (cheap retraining), "
                  "and a missing one is written after computing. --ground-truth codes the generator's "
                  "superquadrics directly (no mesh, no fit).\n\n"
                  "exit status: 0 done; 2 usage error; 3 output not written");
  cmd.add_option("--seed", "S", "seed of the archetype variants, the folds and the network", "1");
  cmd.add_option("--out", "MODEL.yml", "model file to write", "handle_model.yml");
  cmd.add_option("--features", "FEATURES.csv", "feature cache: read if present, else written");
  cmd.add_flag("--regenerate", "recompute the features even if --features exists (and overwrite it)");
  cmd.add_flag("--ground-truth", "code the generator's superquadrics instead of segmenting and fitting");
  cmd.add_option("--variants", "N", "variants per archetype", "72");
  cmd.add_option("--folds", "K", "cross-validation folds", "10");
  cmd.add_option("--threads", "T", "objects processed in parallel (0: all cores)", "0");
  cmd.add_option("--epochs", "E", "back-propagation epochs at most", "1500");
  cmd.parse(args);
  if (cmd.help_requested()) {
    std::cout << cmd.help();
    return kExitOk;
  }
  const long long seed = cmd.integer_option("--seed");
  const long long variants = cmd.integer_option("--variants");
  const long long folds = cmd.integer_option("--folds");
  const long long threads = cmd.integer_option("--threads");
  const long long epochs = cmd.integer_option("--epochs");
  if (seed < 0) throw UsageError("--seed must be >= 0");
  if (variants < 2 || variants > 10000) throw UsageError("--variants must be in [2, 10000]");
  if (folds < 2 || folds > 100) throw UsageError("--folds must be in [2, 100]");
  if (threads < 0 || threads > 256) throw UsageError("--threads must be in [0, 256]");
  if (epochs < 1 || epochs > 1000000) throw UsageError("--epochs must be in [1, 1000000]");

  TrainingFeatures features;
  const bool have_cache = cmd.has_option("--features") && !cmd.flag("--regenerate") &&
                          std::ifstream(cmd.option("--features")).good();
  if (have_cache) {
    features = read_training_features_csv(cmd.option("--features"));
    std::cout << "read " << features.examples.size() << " examples from " << cmd.option("--features") << "\n";
  } else if (cmd.flag("--ground-truth")) {
    features = ground_truth_training_features(static_cast<int>(variants), static_cast<std::uint64_t>(seed));
  } else {
    TrainingFeatureOptions options;
    options.variants = static_cast<int>(variants);
    options.seed = static_cast<std::uint64_t>(seed);
    options.threads = static_cast<int>(threads);
    features = compute_training_features(options, [](int done, int total) {
      if (done % 48 == 0 || done == total) std::cerr << "  features: " << done << " / " << total << " objects\n";
    });
  }
  if (!have_cache) {
    std::cout << features.examples.size() << " examples in " << features.seconds << " s: " << features.segmented
              << " segmented into the two parts, " << features.fallbacks
              << " fell back to the generator's labels, " << features.failed_fits << " part fits without status ok\n";
    if (cmd.has_option("--features")) {
      try {
        write_training_features_csv(cmd.option("--features"), features);
      } catch (const std::runtime_error& e) {
        std::cerr << "gbc train: " << e.what() << "\n";
        return kExitOutputError;
      }
      std::cout << "wrote " << cmd.option("--features") << "\n";
    }
  } else {
    std::cout << "  " << features.segmented << " segmented, " << features.fallbacks << " generator-label fallbacks\n";
  }
  HandleClassifierOptions options;
  options.seed = static_cast<std::uint64_t>(seed);
  options.max_epochs = static_cast<int>(epochs);
  const CrossValidationResult cv = cross_validate(features.examples, static_cast<int>(folds), options);
  std::printf("%d-fold cross-validation (16-%d-1 MLP, back-propagation, seed %lld):\n", cv.folds,
              options.hidden_units, seed);
  for (int f = 0; f < cv.folds; ++f) {
    std::printf("  fold %2d: train %6.2f %%  test %6.2f %%\n", f, 100.0 * cv.train_accuracy[static_cast<size_t>(f)],
                100.0 * cv.test_accuracy[static_cast<size_t>(f)]);
  }
  std::printf("  mean:    train %6.2f %%  test %6.2f %%   (thesis 5.1: 99.45 %% / 98.97 %%)\n",
              100.0 * cv.mean_train_accuracy, 100.0 * cv.mean_test_accuracy);
  if (!cv.misclassified.empty()) {
    std::cout << "  test-fold errors:";
    for (const std::string& m : cv.misclassified) std::cout << " " << m;
    std::cout << "\n";
  }
  const HandleClassifier model = HandleClassifier::train(features.examples, options);
  std::printf("model on all %zu examples: %.2f %% of them right\n", features.examples.size(),
              100.0 * classification_accuracy(model, features.examples));
  try {
    model.save(cmd.option("--out"));
  } catch (const std::runtime_error& e) {
    std::cerr << "gbc train: " << e.what() << "\n";
    return kExitOutputError;
  }
  std::cout << "wrote " << cmd.option("--out") << " (" << model.version() << ")\n";
  return kExitOk;
}

}  // namespace gbc::cli
