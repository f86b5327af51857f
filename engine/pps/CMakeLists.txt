# engine/pps: the peripersonal-space engine. A pure library on core (Eigen):
# no Bullet, GL, ImGui, nor skin/robot; it works on taxel poses and object states.
periskin_add_layer(pps
  SOURCES
    params.cpp
    receptive_field.cpp
    representation.cpp
    part_representation.cpp
    activation_evaluator.cpp
    original_parzen.cpp
    event_learner.cpp
    text_support.cpp
    pps_file.cpp
    ini_format.cpp
    single_taxel_model.cpp
    journal_replay.cpp
  DEPS core)
