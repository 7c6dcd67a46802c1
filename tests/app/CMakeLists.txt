# Tests of the `hf` command line: GoogleTest suites of its parts linked in-process
# (tests/app/*.cpp against hf_cli), and ctest entries that run the built binary through
# check-hf.sh. Tests that need ../shared/data exit 77 and report as skipped without it.
if(NOT TARGET hf_cli)
  return()
endif()

file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hf_test_app ${_sources})
hf_target_defaults(hf_test_app)
target_include_directories(hf_test_app PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../engine/common)
target_link_libraries(hf_test_app PRIVATE hf_cli GTest::gtest_main)
target_compile_definitions(hf_test_app PRIVATE HF_SHARED_DATA="${HF_SHARED_DATA}"
                                               HF_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
gtest_discover_tests(hf_test_app DISCOVERY_TIMEOUT 60 PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

set(_check ${CMAKE_CURRENT_SOURCE_DIR}/check-hf.sh)
set(_hf $<TARGET_FILE:hf>)
set(_tmp ${CMAKE_CURRENT_BINARY_DIR}/tmp)
set(_oni ${HF_SHARED_DATA}/oni/bin/data/test.oni)
set(_7scenes ${HF_SHARED_DATA}/7scenes-redkitchen-000-299/data)
set(_tumImages ${HF_SHARED_DATA}/tum/fr1-360-5frames/data_examples/TUM)
# The folder name says fr1, so the TUM reader picks the Freiburg 1 calibration.
set(_tum ${_tmp}/rgbd_dataset_freiburg1_360)

# hf_cli_test(<name> <check-hf.sh arguments> -- <hf arguments>)
function(hf_cli_test name)
  add_test(NAME hf.${name} COMMAND sh ${_check} ${ARGN})
  set_tests_properties(hf.${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endfunction()

hf_cli_test(version --expect "^hf ${PROJECT_VERSION} " --expect "CUDA (yes|no)" --expect "OpenNI2 (yes|no)"
            --expect "JPEG (yes|no)" -- ${_hf} --version)
hf_cli_test(help --expect "^  info +" --expect "^  convert +" --expect "--device D" -- ${_hf} --help)
hf_cli_test(verb_help --expect "^Usage: hf convert SOURCE DATASET" --expect "--frames N" -- ${_hf} convert --help)
hf_cli_test(no_verb --exit 2 --expect "^Usage: hf" -- ${_hf})
hf_cli_test(unknown_verb --exit 2 --one-line-stderr --expect "did you mean info" -- ${_hf} inf x)
hf_cli_test(unknown_flag --exit 2 --one-line-stderr --expect "did you mean --json" --expect "valid options: --json"
            -- ${_hf} info --jsn x)
hf_cli_test(bad_number --exit 2 --one-line-stderr --expect "--every: 'two' is not a whole number"
            -- ${_hf} convert x y --every two)
hf_cli_test(bad_device --exit 2 --one-line-stderr --expect "'gpu' is not a device" -- ${_hf} info --device gpu x)
hf_cli_test(bad_input --exit 1 --one-line-stderr --expect "^hf info: .*/nonexistent/source.* does not exist"
            -- ${_hf} info /nonexistent/source)
hf_cli_test(convert.bad_input --exit 1 --one-line-stderr --expect "/nonexistent/source"
            -- ${_hf} convert /nonexistent/source ${_tmp}/never-written)

hf_cli_test(info.7scenes --needs ${_7scenes} --expect "^kind +7scenes" --expect "^frames +300"
            --expect "^resolution +640x480" --expect "^depth +frame 0: min [0-9.]+ m" --expect "^ground truth +yes"
            -- ${_hf} info ${_7scenes})
hf_cli_test(info.oni --needs ${_oni} --expect "^kind +oni" --expect "^frames +12" --expect "^resolution +640x480"
            --expect "^intrinsics +fx=5[0-9][0-9]\\." --expect "^ground truth +no" -- ${_hf} info ${_oni})
hf_cli_test(info.oni.json --needs ${_oni} --expect "\"frames\":12," --expect "\"live\":false" --expect "\"width\":640"
            -- ${_hf} info --json ${_oni})

add_test(NAME hf.tum.setup COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/make-tum-folder.sh ${_tumImages} ${_tum})
set_tests_properties(hf.tum.setup PROPERTIES SKIP_RETURN_CODE 77 FIXTURES_SETUP hf_tum_folder)
hf_cli_test(info.tum --needs ${_tumImages} --expect "^kind +tum" --expect "^frames +5" --expect "fr1 default"
            --expect "^depth +frame 0: min 0\\.72[0-9] m" -- ${_hf} info ${_tum})
set_tests_properties(hf.info.tum PROPERTIES FIXTURES_REQUIRED hf_tum_folder)

hf_cli_test(convert.oni --needs ${_oni} --fresh ${_tmp}/oni-dataset --expect "^wrote 12 frames"
            -- ${_hf} convert ${_oni} ${_tmp}/oni-dataset)
set_tests_properties(hf.convert.oni PROPERTIES FIXTURES_SETUP hf_oni_dataset)
hf_cli_test(info.converted --needs ${_oni} --expect "^kind +dataset" --expect "^frames +12"
            --expect "^resolution +640x480" --expect "^depth +frame 0: min 0\\.6[0-9]+ m" -- ${_hf} info ${_tmp}/oni-dataset)
set_tests_properties(hf.info.converted PROPERTIES FIXTURES_REQUIRED hf_oni_dataset)
hf_cli_test(convert.refuses_existing --needs ${_oni} --exit 1 --one-line-stderr --expect "already holds a dataset"
            -- ${_hf} convert ${_oni} ${_tmp}/oni-dataset)
set_tests_properties(hf.convert.refuses_existing PROPERTIES FIXTURES_REQUIRED hf_oni_dataset)
hf_cli_test(convert.every --needs ${_oni} --fresh ${_tmp}/oni-every3 --expect "^wrote 4 frames"
            -- ${_hf} convert ${_oni} ${_tmp}/oni-every3 --every 3)

# `hf info` on the output folder of `hf synth` lists the sources inside it.
hf_cli_test(synth.tiny --fresh ${_tmp}/synth-tiny --expect "^wrote [0-9]+ frames" -- ${_hf} synth --preset tiny
            --procedural --out ${_tmp}/synth-tiny)
set_tests_properties(hf.synth.tiny PROPERTIES FIXTURES_SETUP hf_synth_tiny)
hf_cli_test(info.folder_of_sources --expect "^sources +[1-9]" --expect "^  dataset +[0-9]+ frames"
            --expect "^  tum +[0-9]+ frames .*\\(ground truth\\)" -- ${_hf} info ${_tmp}/synth-tiny)
set_tests_properties(hf.info.folder_of_sources PROPERTIES FIXTURES_REQUIRED hf_synth_tiny)

# hf annotate / hf export-bop on the tiny synthetic preset (boxes.json from hf synth).
set(_tinyOrbit ${_tmp}/synth-tiny/tum/tiny-orbit)
hf_cli_test(annotate.help --expect "-wtd, --write-training-data DIR" --expect "-ms, --model-size M .*default: 2\\)"
            --expect "-vs, --volumetric-size N .*default: 256\\)" --expect "--click U,V\\[@F\\]" -- ${_hf} annotate -h)
hf_cli_test(annotate.no_boxes --exit 2 --one-line-stderr --expect "no boxes" -- ${_hf} annotate -if ${_tinyOrbit}
            -wtd ${_tmp}/never-annotated)
hf_cli_test(annotate.bad_click --exit 2 --one-line-stderr --expect "--click: 'middle' is not a pixel"
            -- ${_hf} annotate -if ${_tinyOrbit} -wtd ${_tmp}/never-annotated --click middle)
hf_cli_test(annotate.bad_gap_neighbours --exit 2 --one-line-stderr --expect "--gap-neighbours"
            -- ${_hf} annotate -if ${_tinyOrbit} -wtd ${_tmp}/never-annotated --gap-neighbours 9)
hf_cli_test(annotate.missing_boxes --exit 1 --one-line-stderr --expect "/nonexistent/boxes.json"
            -- ${_hf} annotate -if ${_tinyOrbit} -wtd ${_tmp}/never-annotated --boxes /nonexistent/boxes.json)
hf_cli_test(annotate.tiny --fresh ${_tmp}/annotated-tiny --expect "^annotated 3 frames \\([0-9]+ objects, 0 lost\\)"
            -- ${_hf} annotate -if ${_tinyOrbit} -wtd ${_tmp}/annotated-tiny --boxes ${_tinyOrbit}/boxes.json
            -ms 3 -vs 64 --use-gt-poses --threads 1)
hf_cli_test(annotate.refuses_existing --exit 1 --one-line-stderr --expect "already holds a dataset"
            -- ${_hf} annotate -if ${_tinyOrbit} -wtd ${_tmp}/annotated-tiny --boxes ${_tinyOrbit}/boxes.json -vs 64)
hf_cli_test(annotate.append --expect "^annotated 3 frames" -- ${_hf} annotate -if ${_tinyOrbit}
            -wtd ${_tmp}/annotated-tiny --boxes ${_tinyOrbit}/boxes.json -ms 3 -vs 64 --use-gt-poses --append)
hf_cli_test(export_bop.tiny --fresh ${_tmp}/annotated-tiny-bop --expect "^exported 6 images \\([0-9]+ objects\\) in 1 scene"
            -- ${_hf} export-bop ${_tmp}/annotated-tiny ${_tmp}/annotated-tiny-bop)
hf_cli_test(export_bop.not_a_dataset --fresh ${_tmp}/never-exported --exit 1 --one-line-stderr
            --expect "not a dataset folder" -- ${_hf} export-bop ${CMAKE_CURRENT_SOURCE_DIR} ${_tmp}/never-exported)
set_tests_properties(hf.annotate.no_boxes hf.annotate.bad_click hf.annotate.bad_gap_neighbours hf.annotate.missing_boxes hf.annotate.tiny
                     PROPERTIES FIXTURES_REQUIRED hf_synth_tiny)
set_tests_properties(hf.annotate.tiny PROPERTIES FIXTURES_SETUP hf_annotated_tiny)
set_tests_properties(hf.annotate.refuses_existing PROPERTIES FIXTURES_REQUIRED "hf_synth_tiny;hf_annotated_tiny")
set_tests_properties(hf.annotate.append PROPERTIES FIXTURES_REQUIRED "hf_synth_tiny;hf_annotated_tiny"
                     FIXTURES_SETUP hf_annotated_tiny_appended)
set_tests_properties(hf.export_bop.tiny PROPERTIES FIXTURES_REQUIRED "hf_annotated_tiny;hf_annotated_tiny_appended")
# hf predict / hf detect: help and bad input that need no forest (the in-process suite
# DetectPredictVerbTest trains one and runs both verbs end to end).
hf_cli_test(predict.help --expect "^Usage: hf predict START MAX TESTDIR STATSDIR TREE" --expect "performance.data"
            -- ${_hf} predict --help)
hf_cli_test(detect.help --expect "^Usage: hf detect" --expect "-ifo" --expect "--stride S" -- ${_hf} detect --help)
hf_cli_test(predict.bad_order --exit 2 --one-line-stderr --expect "must not be below START"
            -- ${_hf} predict 15 14 /nonexistent/test /nonexistent/stats /nonexistent/tree-0.json.gz)
hf_cli_test(predict.missing_tree --exit 1 --one-line-stderr --expect "/nonexistent/tree-0.json.gz"
            -- ${_hf} predict 15 15 /nonexistent/test ${_tmp}/never-stats /nonexistent/tree-0.json.gz)
hf_cli_test(detect.no_forest --exit 2 --one-line-stderr --expect "-ifo" -- ${_hf} detect -if /nonexistent/source)
# hf train: the thesis's Listing B.1 verbatim (hf train for curfil_train) on the tiny
# synthetic set, presets, profiling, and one-line reasons for bad input.
set(_listingB1 --trees 3 --maxTrainingSamples 300 --featureCount 250 --numThresholds 20 --samplesPerImage 2000
    --maxDepth 15 --minSampleCount 200 --boxRadius 60 --regionSize 3 --useCIELab false --cacheSizeLimit true
    --maxAdditionalSamples 0 --percentageUsageOfDispersion 50 --trainAllDepths true --randomBucketEachTree true)
hf_cli_test(train.listing_b1 --fresh ${_tmp}/trees-b1 --expect "^trained 3 trees \\([0-9]+ nodes"
            --expect "trees-b1/tree-2.json.gz" -- ${_hf} train --folderTraining ${_tmp}/synth-tiny/dataset
            --outputFolder ${_tmp}/trees-b1 ${_listingB1})
set_tests_properties(hf.train.listing_b1 PROPERTIES FIXTURES_REQUIRED hf_synth_tiny)
hf_cli_test(train.preset_profile --fresh ${_tmp}/trees-fast --expect "^trained 1 trees"
            --expect "feature responses" --expect "histograms" --expect "offset uncertainty" --expect "writing"
            -- ${_hf} train --preset fast --trees 1 --minSampleCount 50 --folderTraining ${_tmp}/synth-tiny/dataset
            --outputFolder ${_tmp}/trees-fast --profile true --randomSeed 5 --device cpu)
set_tests_properties(hf.train.preset_profile PROPERTIES FIXTURES_REQUIRED hf_synth_tiny)
hf_cli_test(train.help --expect "--folderTraining DIR" --expect "--percentageUsageOfDispersion" -- ${_hf} train --help)
hf_cli_test(train.bad_folder --exit 1 --one-line-stderr --expect "/nonexistent/train does not exist"
            -- ${_hf} train --folderTraining /nonexistent/train --outputFolder ${_tmp}/never)
hf_cli_test(train.bad_boolean --exit 2 --one-line-stderr --expect "--useCIELab"
            -- ${_hf} train --folderTraining x --outputFolder y --useCIELab maybe)
hf_cli_test(train.bad_preset --exit 2 --one-line-stderr --expect "fast or standard"
            -- ${_hf} train --folderTraining x --outputFolder y --preset quick)
hf_cli_test(train.bad_parameter --exit 2 --one-line-stderr --expect "--numThresholds"
            -- ${_hf} train --folderTraining x --outputFolder y --numThresholds 0)
# hf fuse and hf ate (docs/fusion.md).
hf_cli_test(fuse.help --expect "^Usage: hf fuse SOURCE" --expect "--volume-size" --expect "--icp-iterations A,B,C"
            -- ${_hf} fuse --help)
hf_cli_test(fuse.bad_input --exit 1 --one-line-stderr --expect "/nonexistent/source" -- ${_hf} fuse /nonexistent/source)
hf_cli_test(fuse.bad_iterations --exit 2 --one-line-stderr --expect "--icp-iterations: '10,5' has 2 values"
            -- ${_hf} fuse x --icp-iterations 10,5)
hf_cli_test(fuse.bad_voxels --exit 2 --one-line-stderr --expect "--voxels" -- ${_hf} fuse x --voxels 2)
# A slower tiny orbit (60 frames at 160x120) that KinectFusion can follow.
hf_cli_test(fuse.synth.setup --fresh ${_tmp}/fuse-synth --expect "^wrote [0-9]+ frames" -- ${_hf} synth --preset tiny
            --procedural --frames 60 --width 160 --height 120 --out ${_tmp}/fuse-synth)
set_tests_properties(hf.fuse.synth.setup PROPERTIES FIXTURES_SETUP hf_fuse_synth)
hf_cli_test(fuse.synth --expect "^60 frames: 59 tracked, 0 lost"
            --expect "^mesh .*tiny.ply \\([1-9][0-9]* triangles\\)" --expect "^integrate +[0-9]+"
            -- ${_hf} fuse ${_tmp}/fuse-synth/tum/tiny-orbit --volume-size 3 --voxels 128 --profile
            --trajectory ${_tmp}/tiny-trajectory.txt --mesh ${_tmp}/tiny.ply --render ${_tmp}/tiny.png)
set_tests_properties(hf.fuse.synth PROPERTIES FIXTURES_REQUIRED hf_fuse_synth FIXTURES_SETUP hf_fuse_tiny)
hf_cli_test(ate.synth --expect "^pairs +60 of 60 estimated poses" --expect "^ATE rmse +0\\.0[0-2][0-9]* m"
            -- ${_hf} ate ${_tmp}/tiny-trajectory.txt ${_tmp}/fuse-synth/tum/tiny-orbit/groundtruth.txt)
set_tests_properties(hf.ate.synth PROPERTIES FIXTURES_REQUIRED "hf_fuse_tiny;hf_fuse_synth")
hf_cli_test(ate.bad_input --exit 1 --one-line-stderr --expect "does not exist" -- ${_hf} ate /nonexistent/a.txt x)
hf_cli_test(fuse.7scenes --needs ${_7scenes} --expect "^40 frames: 39 tracked, 0 lost"
            -- ${_hf} fuse ${_7scenes} --frames 40 --volume-size 4 --voxels 128 --volume-near -1 --no-color
            --trajectory ${_tmp}/7scenes-40.txt)
set_tests_properties(hf.fuse.7scenes PROPERTIES FIXTURES_SETUP hf_fuse_7scenes)
hf_cli_test(ate.7scenes --needs ${_7scenes} --expect "^pairs +40 of 40" --expect "^ATE rmse +0\\.0[01][0-9]* m"
            -- ${_hf} ate ${_tmp}/7scenes-40.txt ${_7scenes})
set_tests_properties(hf.ate.7scenes PROPERTIES FIXTURES_REQUIRED hf_fuse_7scenes)
# hf predict: the thesis's Listing B.2 (hf predict for curfil_predict) on the forest of Listing B.1 above.
set_tests_properties(hf.train.listing_b1 PROPERTIES FIXTURES_SETUP hf_trees_b1)
hf_cli_test(predict.listing_b2 --fresh ${_tmp}/stats-b2 --expect "^depth 15: AP [0-9.]+"
            --expect "^wrote performance.data, precision_recall.data, confusion_matrix.data"
            -- ${_hf} predict 15 15 ${_tmp}/synth-tiny/dataset ${_tmp}/stats-b2 ${_tmp}/trees-b1/tree-0.json.gz
            ${_tmp}/trees-b1/tree-1.json.gz ${_tmp}/trees-b1/tree-2.json.gz)
set_tests_properties(hf.predict.listing_b2 PROPERTIES FIXTURES_REQUIRED "hf_synth_tiny;hf_trees_b1")
