periskin_add_test(pps_test
  SOURCES
    params_test.cpp
    receptive_field_test.cpp
    representation_test.cpp
    part_representation_test.cpp
    activation_evaluator_test.cpp
    original_parzen_test.cpp
    journal_replay_test.cpp
    event_learner_test.cpp
    text_support_test.cpp
    pps_file_test.cpp
    ini_format_test.cpp
    single_taxel_model_test.cpp
  LIBS periskin_pps)
