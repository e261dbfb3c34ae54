# sign_hand_eval: the offline evaluation (protocols, parameter search, rejection calibration,
# session scores, reports and figures) over the core's classifiers.
sign_hand_add_library(sign_hand_eval)
# cairo: the figures (src/figure.cpp; no public header includes cairo.h).
target_link_libraries(sign_hand_eval PUBLIC sign_hand_core PRIVATE PkgConfig::CAIRO)
