"""The pipeline's stages, one module per rule kind, each with the same entry:

    run(inputs, outputs, params, log)

inputs and outputs map names to paths (or lists of paths), params holds the rule's config slice as
plain builtins in paper units, log is the job's log file. A stage reads its inputs, converts units
once (incline.units), calls the library, which knows nothing of files, and writes each output
atomically (incline.output) with its provenance. Every rule script is one call to a stage's run.

Modules: bed, simulate, trace, cube, fit, table1, scorecard, figure, bed_figure, regime_map;
deps finds the source files a stage depends on, for the rules' code inputs.
This package imports none of them, so a job loads only its own stage.
"""
