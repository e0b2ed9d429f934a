#pragma once
// `stria bench scan`: frames already in memory (1280x1024 Mono8 with one stripe) through stripe
// extraction and triangulation into the organized cloud, on all cores.
namespace stria::ops {

struct ScanBenchResult {
  double fps = 0;
  int width = 0, height = 0, frames = 0, threads = 0;
  double valid_fraction = 0;  // of cloud cells, a sanity check that work was done
};

ScanBenchResult measureScanSpeed(int width = 1280, int height = 1024, int frames = 400);

}  // namespace stria::ops
