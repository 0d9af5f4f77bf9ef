#pragma once
// What the encoder may throw away. Each precision is the largest error, per value (per axis for positions),
// that the caller accepts between a point's input and its decoded value; the encoder turns it into Draco
// quantisation bits for that attribute over the attribute's own range (see Quantisation.hpp). Smaller
// precision = more bits = more bytes.
namespace thermolio::codec {

struct EncodeOptions {
  // Per axis; the 3-D error is at most sqrt(3) times this. 2 mm is a tenth of the Mid-70's ranging noise.
  double position_precision_m = 0.002;
  // Below the camera's NETD (< 35 mK) would only encode noise; 0.02 keeps 0.5 degC defect contrasts intact.
  double temperature_precision_c = 0.02;
  // Livox reflectivity is an integer 0-255: an error of at most 1 keeps it usable for segmentation.
  double intensity_precision = 1.0;
  // Points of a Mid-70 are 10 us apart; 1 us keeps their order and deskewing exact enough.
  double time_precision_s = 1e-6;
  // Voxel statistics (map tiles). Standard deviation, minimum and maximum: as the temperature.
  double temperature_statistics_precision_c = 0.02;
  // Below 0.5 the decoded count rounds back to the exact integer.
  double observations_precision = 0.49;
  // First/last observation of a voxel relative to its tile's stamp: a map spans minutes to hours, and 10 ms
  // says when a surface was seen better than anyone needs. float32 itself limits it: Draco's float
  // arithmetic costs ~5e-7 of the extent, so 10 ms holds for tiles whose times span up to ~5 hours.
  double voxel_time_precision_s = 0.01;
  // A tile holds at most two voxel sizes (coarse and stationary-fine): one size costs no bits at all
  // (zero extent), two need a few; 10 um tells 2 cm from 5 mm with room to spare.
  double voxel_size_precision_m = 1e-5;
  // false: Draco's kd-tree method, which reorders the points and codes all attributes as one k-d tree; best
  // for clouds without a useful order (a 500 k map tile: 2.1 B/point against 5.5 sequential). true: the
  // sequential method, which keeps the input order exactly and delta-codes along it; for a scan still in
  // acquisition order it is smaller and faster (100 k scan: 3.3 against 3.75 B/point, and with per-point
  // time 3.4 against 6.1, since time in kd-tree order is noise). Figures from bench_codec.
  bool keep_order = false;
  // Draco speed 0 (smallest, slowest) .. 10 (fastest, largest), used for both encoding and decoding. For the
  // kd-tree method it sets the compression level min(10 - speed, 6); 0-4 all mean level 6, which adds axis
  // selection: about 10 % smaller, about 50 % slower to encode.
  int speed = 5;
};

}  // namespace thermolio::codec
