# cli: the headless runner's commands (every `lintel --no-gui ...`), Qt-free.
lintel_add_library(lintel_cli
  SOURCES calibrate_capture_command.cpp calibrate_command.cpp check_command.cpp cli.cpp cli_args.cpp
          eval_command.cpp eval_outputs.cpp interrupt.cpp labelled_input.cpp loop_command.cpp loop_session.cpp loop_speech.cpp progress.cpp report_dir.cpp
          replay_command.cpp runner_events.cpp
          run_command.cpp sheet_command.cpp sim_eval_command.cpp sim_report.cpp train_command.cpp tune_command.cpp
          verify_command.cpp
  PUBLIC_DEPS lintel_core lintel_calibration
  PRIVATE_DEPS CLI11::CLI11 opencv_imgcodecs)
