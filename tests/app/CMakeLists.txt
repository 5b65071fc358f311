# CLI tests: run the real binary and check exit codes and messages.
function(orogen_cli_test name rc regex)
  add_test(NAME cli.${name} COMMAND ${OROGEN_EXPECT} ${rc} ${regex} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

set(O $<TARGET_FILE:orogen>)
# ---- the CLI fuzz test (issue 16 item 3): its own file; the only CLI test of the sanitizer tree ----------------
include(${CMAKE_CURRENT_SOURCE_DIR}/cli_fuzz.cmake)
if(OROGEN_SANITIZE)
  return()
endif()
orogen_cli_test(help_lists_generate 0 "^  generate " -- ${O} --help)
orogen_cli_test(help_lists_render 0 "^  render " -- ${O} --help)
orogen_cli_test(version 0 "^orogen [0-9]+\\.[0-9]+\\.[0-9]+" --lines 1 -- ${O} --version)
orogen_cli_test(unknown_flag 2 "^error: .*--bogus" --lines 1 -- ${O} --bogus)
orogen_cli_test(unknown_subcommand 2 "^error: " --lines 1 -- ${O} frobnicate now)
orogen_cli_test(generate_negative_size 2 "^error: --size -3: must be between 2 and 16385$" --lines 1
                -- ${O} generate --size -3)
# --threads beyond kMaxThreads used to crash (a segmentation fault at 100000); now one line and exit 2.
orogen_cli_test(generate_absurd_threads 2 "^error: --threads 100000: must be between 0 \\(all cores\\) and 1024$" --lines 1
                -- ${O} generate --preset fbm --size 33 --threads 100000 -o ${CMAKE_CURRENT_BINARY_DIR}/threads.png)
orogen_cli_test(generate_zero_size 2 "^error: --size 0: must be between 2 and 16385$" --lines 1
                -- ${O} generate --size 0)
orogen_cli_test(generate_bad_size_text 2 "^error: --size big: expected N, WxH" --lines 1
                -- ${O} generate --size big)

# ---- orogen generate (issue 4) ------------------------------------------------------------------------
set(GEN_OUT ${CMAKE_CURRENT_BINARY_DIR}/generate-out)
file(MAKE_DIRECTORY ${GEN_OUT})
set(GEN_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
orogen_cli_test(generate_png_stats 0
                "^\\{\"width\":65,\"height\":65,\"threads\":1,\"evaluate_ms\":[0-9.]+,\"export_ms\":[0-9.]+,\"min\":[0-9.e+-]+,\"max\":[0-9.e+-]+,\"mean\":[0-9.e+-]+\\}$"
                --lines 1 -- ${O} generate --preset fbm --size 65 --threads 1 --stats -o ${GEN_OUT}/fbm.png)
# These check the output (generate_checks.sh): the heights, sizes, bytes and project contents, not the exit code.
set(GEN_CHECKS ${CMAKE_CURRENT_SOURCE_DIR}/generate_checks.sh ${O} ${GEN_OUT} ${GEN_DATA})
orogen_cli_test(generate_set_by_id 0 "^ok$" -- ${GEN_CHECKS} set_by_id)
orogen_cli_test(generate_set_by_name 0 "^ok$" -- ${GEN_CHECKS} set_by_name)
orogen_cli_test(generate_every_format 0 "^ok$" -- ${CMAKE_CURRENT_SOURCE_DIR}/generate_formats.sh ${O} ${GEN_OUT})
orogen_cli_test(generate_hydrology_ports 0 "^\\{\"width\":129,\"height\":129," --lines 1
                -- ${O} generate ${GEN_DATA}/hydrology_small.xml --stats -o ${GEN_OUT}/hydrology.png
                --export fill:lakes=${GEN_OUT}/lakes.png --export flow:wetness=${GEN_OUT}/wetness.png
                --export rivers:rivers=${GEN_OUT}/rivers.png --export rivers:water=${GEN_OUT}/water.exr)
orogen_cli_test(generate_engine_size_warning 0 "^warning: 1000 is not an Unreal landscape size \\(nearest: 505 or 1009\\)"
                -- ${O} generate --preset fbm --size 1000 --save-project ${GEN_OUT}/w.xml)
orogen_cli_test(generate_engine_preset_size 0 "^ok$" -- ${GEN_CHECKS} engine_preset_size)
orogen_cli_test(generate_project_file 0 "^ok$" -- ${GEN_CHECKS} project_file)
orogen_cli_test(generate_sea_level 0 "^ok$" -- ${GEN_CHECKS} sea_level)
orogen_cli_test(generate_unknown_extension 2 "^error: -o .*x\\.bmp: unknown output extension '\\.bmp' \\(known: \\.png" --lines 1
                -- ${O} generate --preset fbm --size 33 -o ${GEN_OUT}/x.bmp)
orogen_cli_test(generate_bad_set_value 2 "^error: --set fbm.octaves=99: node 'fbm': parameter 'octaves': value 99 is out of range" --lines 1
                -- ${O} generate --preset fbm --size 33 --set fbm.octaves=99 -o ${GEN_OUT}/x.png)
orogen_cli_test(generate_bad_set_key 2 "^error: --set fbm.octaevs=3: node 'fbm': parameter 'octaevs': unknown parameter \\(known: octaves" --lines 1
                -- ${O} generate --preset fbm --size 33 --set fbm.octaevs=3 -o ${GEN_OUT}/x.png)
orogen_cli_test(generate_bad_set_node 2 "^error: --set nope.x=1: no node with id or name 'nope'" --lines 1
                -- ${O} generate --preset fbm --size 33 --set nope.x=1 -o ${GEN_OUT}/x.png)
orogen_cli_test(generate_bad_set_syntax 2 "^error: --set octaves: setting 'octaves': expected NODE.KEY=VALUE" --lines 1
                -- ${O} generate --preset fbm --set octaves -o ${GEN_OUT}/x.png)
orogen_cli_test(generate_unknown_preset 2 "^error: --preset unknown preset 'atlantis' \\(known: .*fbm" --lines 1
                -- ${O} generate --preset atlantis -o ${GEN_OUT}/x.png)
orogen_cli_test(generate_project_and_preset 2 "^error: give either a project file or --preset, not both$" --lines 1
                -- ${O} generate ${GEN_DATA}/two_nodes.xml --preset fbm -o ${GEN_OUT}/x.png)
orogen_cli_test(generate_bad_seed 2 "^error: --seed -1: must be a whole number between 0 and 4294967295$" --lines 1
                -- ${O} generate --preset fbm --seed -1 -o ${GEN_OUT}/x.png)
orogen_cli_test(generate_bad_threads 2 "^error: --threads -2: must be between 0 \\(all cores\\) and 1024$" --lines 1
                -- ${O} generate --preset fbm --threads -2 -o ${GEN_OUT}/x.png)
orogen_cli_test(generate_bad_bits 2 "^error: --bits 8: tiff takes 16 or 32$" --lines 1
                -- ${O} generate --preset fbm --bits 8 -o ${GEN_OUT}/x.tif)
orogen_cli_test(generate_nothing_to_write 2 "^error: nothing to write" --lines 1 -- ${O} generate --preset fbm)
orogen_cli_test(generate_missing_project 1 "^error: .*absent\\.xml: cannot open project" --lines 1
                -- ${O} generate ${GEN_DATA}/absent.xml -o ${GEN_OUT}/x.png)
orogen_cli_test(generate_malformed_project 1 "^error: .*malformed\\.xml:4: malformed XML" --lines 1
                -- ${O} generate ${GEN_DATA}/malformed.xml -o ${GEN_OUT}/x.png)
orogen_cli_test(generate_unknown_node_type 1 "^error: .*unknown_type\\.xml:4: node 'hills': unknown node type 'fractal' \\(known: " --lines 1
                -- ${O} generate ${GEN_DATA}/unknown_type.xml -o ${GEN_OUT}/x.png)
# Unwritable output: exit 1, one line, and nothing (not even a temporary file) is left behind where the write
# was aimed (generate_unwritable.sh: targets that fail for root too).
orogen_cli_test(generate_unwritable_folder 1 "^error: -o /nonexistent-orogen/x\\.png: folder /nonexistent-orogen does not exist$" --lines 1
                -- ${O} generate --preset fbm --size 33 -o /nonexistent-orogen/x.png)
orogen_cli_test(generate_unwritable_leaves_nothing 0 "^ok$"
                -- ${CMAKE_CURRENT_SOURCE_DIR}/generate_unwritable.sh ${O} ${GEN_OUT})
# --mesh-error METRES (issue 26, mesh exports): the error-bounded mesh, its bound kept and reported; bad values
# and sizes are usage errors before any evaluation.
orogen_cli_test(generate_mesh_error 0 "^ok$" -- python3 -c "
import json, subprocess, sys
out = sys.argv[1] + '/bounded.glb'
subprocess.run([sys.argv[2], 'generate', '--preset', 'alpine', '--size', '129', '--mesh-error', '2', '-o', out], check=True)
m = json.load(open(out + '.json'))
e = m['mesh_error_m']
assert e['bound'] == 2 and 0 < e['measured'] <= 2, e
assert m['vertices']['count'] < 129 * 129, m['vertices']
print('ok')" ${GEN_OUT} ${O})
orogen_cli_test(generate_mesh_error_size 2 "^error: --mesh-error needs a square grid of 2\\^n \\+ 1 samples \\(65, 129, \\.\\.\\., 4097\\), not 100x100" --lines 1
                -- ${O} generate --preset fbm --size 100 --mesh-error 1 -o ${GEN_OUT}/m.glb)
orogen_cli_test(generate_mesh_error_negative 2 "^error: --mesh-error -1: must be 0 \\(every sample\\) or a positive number of metres" --lines 1
                -- ${O} generate --preset fbm --size 65 --mesh-error -1 -o ${GEN_OUT}/m.glb)
orogen_cli_test(generate_mesh_error_raster 2 "^error: --mesh-error applies to \\.obj/\\.glb output only$" --lines 1
                -- ${O} generate --preset fbm --size 65 --mesh-error 1 -o ${GEN_OUT}/m.png)
# A run that fails on a full disk (a real small tmpfs) leaves every earlier file as it was (issue 26 item 1).
orogen_cli_test(generate_disk_full_keeps_files 0 "^ok$" -- ${CMAKE_CURRENT_SOURCE_DIR}/generate_disk_full.sh ${O})
orogen_cli_test(generate_help_lists_flags 0 "--normal-map" -- ${O} generate --help)

# ---- node ports (issue 12): --export NODE[:PORT]=FILE for every erosion port and image format
orogen_cli_test(generate_export_ports 0 "^ok$" -- ${CMAKE_CURRENT_SOURCE_DIR}/generate_ports.sh ${O} ${GEN_OUT} ${GEN_DATA})

# ---- the explicit output (issue 27): --export outputs.NAME writes a named output; an unknown name lists them
orogen_cli_test(generate_named_output 0 "^ok$" -- ${CMAKE_CURRENT_SOURCE_DIR}/generate_outputs.sh ${O} ${GEN_OUT} ${GEN_DATA})
# --link (issue 27 item 2): a map-driven parameter from the command line, saved and read back; bad links exit 2.
orogen_cli_test(generate_link_param 0 "^ok$" -- ${CMAKE_CURRENT_SOURCE_DIR}/link_param.sh ${O} ${GEN_OUT})
orogen_cli_test(generate_link_not_per_sample 2 "^error: --link flanks.octaves=island: .*no input or per-sample parameter 'octaves' \\(it has: input, mask, amplitude\\)"
                --lines 1 -- ${O} generate --preset volcanic-island --size 65 -o ${GEN_OUT}/bad-link.png
                --link flanks.octaves=island)
orogen_cli_test(generate_set_an_input 2 "^error: --set flanks.mask=island: .*'mask' is an input of this ridged node, not a parameter: link it with --link flanks.mask=OTHER"
                --lines 1 -- ${O} generate --preset volcanic-island --size 65 -o ${GEN_OUT}/set-input.png
                --set flanks.mask=island)
orogen_cli_test(generate_link_bad_range 2 "^error: --link flanks.amplitude=island,0,9: .*map range 0..9 must lie between 0 and 4"
                --lines 1 -- ${O} generate --preset volcanic-island --size 65 -o ${GEN_OUT}/bad-range.png
                --link flanks.amplitude=island,0,9)
orogen_cli_test(generate_unknown_named_output 2 "^error: --export outputs.nope=.*: no output 'outputs.nope' \\(named outputs: outputs.rock-mask\\)$"
                --lines 1 -- ${O} generate ${GEN_DATA}/named_outputs.xml -o ${GEN_OUT}/unknown-output.png
                --export outputs.nope=${GEN_OUT}/nope.png)

# ---- path node (issue 13): --export-paths FILE.{geojson,csv}, the beds' grade along the polylines
orogen_cli_test(generate_export_paths 0 "^ok$" -- ${CMAKE_CURRENT_SOURCE_DIR}/generate_paths.sh ${O} ${GEN_OUT} ${GEN_DATA})
# Sculpt and paint (issue 29): strokes applied by generate, the mask baked to 16-bit PNG/EXR, the project round trip.
orogen_cli_test(generate_sculpt 0 "^ok$" -- ${CMAKE_CURRENT_SOURCE_DIR}/generate_sculpt.sh ${O} ${GEN_OUT} ${GEN_DATA})
# ... the sculpt delta and the paint mask baked to 16-bit PNG/EXR and loaded back through the `layer` parameter.
orogen_cli_test(generate_sculpt_bake 0 "^ok$" -- ${CMAKE_CURRENT_SOURCE_DIR}/generate_sculpt_bake.sh ${O} ${GEN_OUT} ${GEN_DATA})
# docs/sculpting.md's example projects (issue 29 item 7) evaluate, and the valley-town plateau is flat.
orogen_cli_test(sculpt_examples 0 "^ok$" -- ${CMAKE_CURRENT_SOURCE_DIR}/sculpt_examples.sh ${O} ${GEN_OUT}
                ${PROJECT_SOURCE_DIR}/docs/examples)

# ---- orogen analyze ------------------------------------------------------------------------------------
orogen_cli_test(analyze_json 0 "^ok$" -- ${CMAKE_CURRENT_SOURCE_DIR}/analyze_checks.sh ${O} ${GEN_OUT})
# a real 3" DEM (python-matplotlib-data, in build.sh's PACKAGES): theta by chi and slope-area, Hack, depressions
orogen_cli_test(analyze_real_dem 0 "^ok$" -- ${CMAKE_CURRENT_SOURCE_DIR}/analyze_real_dem.sh ${O} ${GEN_OUT}
                /usr/share/matplotlib/mpl-data/sample_data/jacksboro_fault_dem.npz)
# the realism report against the same real DEM at 80 m (tools/dem/npz_to_heightmap.py), --reference, theta's source
orogen_cli_test(analyze_realism 0 "^ok$" -- ${CMAKE_CURRENT_SOURCE_DIR}/analyze_realism.sh ${O} ${GEN_OUT}
                /usr/share/matplotlib/mpl-data/sample_data/jacksboro_fault_dem.npz ${PROJECT_SOURCE_DIR})
orogen_cli_test(erosion_presets_realism 0 "^ok$" -- ${CMAKE_CURRENT_SOURCE_DIR}/erosion_presets_realism.sh ${O} ${GEN_OUT})
# Project files from before issue 28 (the presets as they were, without the new stream-power keys) give the old
# heights to the last bit: the statistics the binary of fc9c024 printed for them at 1025².
orogen_cli_test(generate_legacy_stream_power 0 "\"min\":300\\.84967613220215,\"max\":764\\.2617225646973,\"mean\":487\\.9345436906616"
                -- ${O} generate ${CMAKE_CURRENT_SOURCE_DIR}/data/river-valleys-before-issue28.xml --size 1025 --stats
                -o ${GEN_OUT}/legacy-rv.r16)
orogen_cli_test(generate_legacy_eroded_alps 0 "\"min\":1022\\.9626893997192,\"max\":2306\\.4608573913574,\"mean\":1519\\.1124496606617"
                -- ${O} generate ${CMAKE_CURRENT_SOURCE_DIR}/data/eroded-alps-before-issue28.xml --size 1025 --stats
                -o ${GEN_OUT}/legacy-alps.r16)
orogen_cli_test(analyze_table 0 "concavity theta \\(chi\\) +[0-9.]+ \\(R\\^2 [0-9.]+\\) +(ok|lo|hi) 0\\.4-0\\.6"
                -- ${O} analyze --preset alpine --size 65)
orogen_cli_test(help_lists_analyze 0 "^  analyze " -- ${O} --help)
orogen_cli_test(analyze_missing_file 1 "^error: .*absent\\.png: no such file$" --lines 1
                -- ${O} analyze ${GEN_DATA}/absent.png)
orogen_cli_test(analyze_bad_file 1 "^error: .*not_an_image\\.png: cannot read image" --lines 1
                -- ${O} analyze ${GEN_DATA}/not_an_image.png --json)
orogen_cli_test(analyze_file_and_preset 2 "^error: give either a heightmap file or --preset, not both$" --lines 1
                -- ${O} analyze ${GEN_DATA}/not_an_image.png --preset fbm)
orogen_cli_test(analyze_bad_max_height 2 "^error: --max-height -1: must be above 0" --lines 1
                -- ${O} analyze --preset fbm --size 33 --max-height -1)
orogen_cli_test(generate_progress_names_the_node 0 "^ok" -- ${CMAKE_CURRENT_SOURCE_DIR}/generate_progress.sh ${O} ${GEN_DATA} ${GEN_OUT})

# ---- L-system node (issue 13): the example project, and its rule and cap errors as one line, exit 2
# (no brackets in these arguments: CMake lists do not split inside [ ])
orogen_cli_test(generate_lsystem_valleys 0
                "^\\{\"width\":129,\"height\":129,\"threads\":1,.*\"min\":[0-9.e+-]+,\"max\":[0-9.e+-]+"
                --lines 1 -- ${O} generate ${GEN_DATA}/lsystem_valleys.xml --size 129 --threads 1 --stats -o ${GEN_OUT}/lsystem.png)
orogen_cli_test(generate_lsystem_bad_rule 2
                "^error: .*lsystem_valleys\\.xml: node 'valleys': parameter 'rules': rule 1 'XX=F': the left side must be one symbol \\(found 'X' at character 2\\)$"
                --lines 1 -- ${O} generate ${GEN_DATA}/lsystem_valleys.xml --size 33 --set valleys.rules=XX=F -o ${GEN_OUT}/x.png)
orogen_cli_test(generate_lsystem_cap 2
                "^error: .*parameter 'iterations': the expanded string would exceed the cap of 2000000 symbols at iteration 7 "
                --lines 1 -- ${O} generate ${GEN_DATA}/lsystem_valleys.xml --size 33 --set valleys.rules=X=XXXXXXXXXX
                --set valleys.iterations=16 -o ${GEN_OUT}/x.png)

# ---- splat maps (issue 14): alpine's layers as normalised weight maps -----------------------------------
orogen_cli_test(generate_splat_maps 0 "^ok$" -- ${CMAKE_CURRENT_SOURCE_DIR}/splat_checks.sh ${O} ${GEN_OUT})

# ---- orogen generate --cache DIR (issue 15 item 4, io/result_cache.hpp) ---------------------------------
foreach(case hit corrupt image evict)
  orogen_cli_test(generate_cache_${case} 0 "^ok$" -- ${CMAKE_CURRENT_SOURCE_DIR}/generate_cache.sh ${O} ${GEN_OUT} ${case})
endforeach()
orogen_cli_test(generate_cache_max_mb_zero 2 "^error: --cache-max-mb 0: must be between 1 and 1048576$" --lines 1
                -- ${O} generate --preset fbm --size 33 --cache ${GEN_OUT} --cache-max-mb 0 -o ${GEN_OUT}/x.png)

# ---- orogen compare (issue 15): B - A of two terrains, a difference image with a legend, JSON stats ----------
set(CMP_CHECKS ${CMAKE_CURRENT_SOURCE_DIR}/compare_checks.sh ${O} ${GEN_OUT})
orogen_cli_test(compare_self_is_zero 0 "^ok$" -- ${CMP_CHECKS} self)
orogen_cli_test(compare_one_parameter 0 "^ok$" -- ${CMP_CHECKS} one_param)
orogen_cli_test(compare_resampled 0 "^ok$" -- ${CMP_CHECKS} resampled)
orogen_cli_test(help_lists_compare 0 "^  compare " -- ${O} --help)
orogen_cli_test(compare_no_output 2 "^error: nothing to write: give -o DIFF\\.png and/or --stats$" --lines 1
                -- ${O} compare fbm fbm --size 33)
orogen_cli_test(compare_missing_b 2 "^error: b is required" --lines 1 -- ${O} compare fbm -o ${GEN_OUT}/x.png)
orogen_cli_test(compare_missing_file 1 "^error: A: .*absent\\.xml: cannot open project" --lines 1
                -- ${O} compare ${GEN_DATA}/absent.xml fbm -o ${GEN_OUT}/x.png)
orogen_cli_test(compare_unknown_preset 2 "^error: B: atlantis: unknown preset 'atlantis' \\(known: .*fbm" --lines 1
                -- ${O} compare fbm atlantis --size 33 --stats)
orogen_cli_test(compare_bad_extension 2 "^error: -o .*x\\.bmp: the difference image is a PNG \\(\\.png\\)$" --lines 1
                -- ${O} compare fbm fbm -o ${GEN_OUT}/x.bmp)
orogen_cli_test(compare_bad_range 2 "^error: --range -1: must be above 0 and at most 1000000" --lines 1
                -- ${O} compare fbm fbm --size 33 --stats --range -1)
orogen_cli_test(compare_different_extents 2 "^error: A is 1000 m wide, B is 10000 m: terrains of different sizes in metres are not compared$"
                --lines 1 -- ${O} compare ${GEN_DATA}/two_nodes.xml fbm --stats)
orogen_cli_test(compare_bad_set_b 2 "^error: B: --set fbm.octaves=99: node 'fbm': parameter 'octaves': value 99 is out of range" --lines 1
                -- ${O} compare fbm fbm --size 33 --set-b fbm.octaves=99 --stats)
orogen_cli_test(compare_unwritable 1 "^error: /nonexistent-orogen/d\\.png: cannot write: folder /nonexistent-orogen does not exist$" --lines 1
                -- ${O} compare fbm fbm --size 33 -o /nonexistent-orogen/d.png)

# ---- big worlds fail cleanly (issue 16): refused before evaluating when the memory limit is too small
# (not in the sanitizer tree: ulimit -v and AddressSanitizer's shadow memory do not mix).
orogen_cli_test(generate_too_big_for_memory 0 "^ok$" -- ${CMAKE_CURRENT_SOURCE_DIR}/memory_checks.sh ${O} ${GEN_OUT}/memory)

# ---- orogen verify FILE (issue 16 item 6): sidecar content hashes, heights recomputed from the recorded
# document (tests/app/verify_checks.sh)
foreach(case formats edit document input usage)
  orogen_cli_test(verify_${case} 0 "^ok$" -- ${CMAKE_CURRENT_SOURCE_DIR}/verify_checks.sh ${O} ${GEN_OUT} ${case})
endforeach()
orogen_cli_test(help_lists_verify 0 "^  verify " -- ${O} --help)
orogen_cli_test(verify_no_file_argument 2 "^error: file is required" --lines 1 -- ${O} verify)

# ---- tiles (issue 17): one tile of a tiled world, exact for local/radius/range nodes, seam pass for global ones
# (tests/app/tile_checks.sh, tile_compare.py)
foreach(case local range global exports stream packs usage)
  orogen_cli_test(generate_tiles_${case} 0 "^ok$" -- ${CMAKE_CURRENT_SOURCE_DIR}/tile_checks.sh ${O} ${GEN_OUT} ${case})
endforeach()

# ---- the encoders of one generate run at once (issue 16 item 2): same bytes, the first failure, nothing left --
foreach(case same fail_one fail_first)
  orogen_cli_test(generate_parallel_exports_${case} 0 "^ok$"
                  -- ${CMAKE_CURRENT_SOURCE_DIR}/generate_parallel_exports.sh ${O} ${GEN_OUT} ${case})
endforeach()

# ---- GeoTIFF, DEM import and orogen stitch (issue 17 item 3, docs/gis.md): read back with gdal-bin's tools;
# each case in its own mktemp -d folder (gis_checks.sh)
foreach(case geotiff_info geotiff_cog geotiff_bad_crs geotiff_dem_import stitch_vrt stitch_tif stitch_refuses
             stitch_generated_tiles)
  orogen_cli_test(${case} 0 "^ok$" -- ${CMAKE_CURRENT_SOURCE_DIR}/gis_checks.sh ${O} ${case})
endforeach()
# GDAL stays out of start-up: `ldd orogen` lists no libgdal, and only a GeoTIFF export loads it.
orogen_cli_test(orogen_does_not_link_gdal 0 "^ok$" -- ${CMAKE_CURRENT_SOURCE_DIR}/gis_checks.sh ${O} no_gdal_at_start)
orogen_cli_test(help_lists_stitch 0 "^  stitch " -- ${O} --help)
orogen_cli_test(stitch_not_a_folder 2 "^error: .*absent: not a folder$" --lines 1 -- ${O} stitch ${GEN_DATA}/absent -o x.vrt)
orogen_cli_test(stitch_bad_extension 2 "^error: -o x\\.png: the mosaic is a \\.vrt \\(GDAL VRT\\) or a \\.tif \\(one GeoTIFF\\)$" --lines 1
                -- ${O} stitch ${GEN_DATA} -o x.png)
# ---- orogen plan (issue 17 item 2): the jobs of a tiled world for GNU parallel, Slurm and Kubernetes ------------
# The scripts exit 0 (ok) or 1 (failed).
function(orogen_plan_test name)
  add_test(NAME cli.plan_${name} COMMAND ${ARGN})
  set_tests_properties(cli.plan_${name} PROPERTIES LABELS cli)
endfunction()
foreach(case files_local files_seam pack bad k8s memory ranges if_changed)
  orogen_plan_test(${case} ${CMAKE_CURRENT_SOURCE_DIR}/plan_checks.sh ${O} ${GEN_DATA} ${case})
endforeach()
orogen_plan_test(parallel ${CMAKE_CURRENT_SOURCE_DIR}/plan_parallel.sh ${O} ${GEN_DATA})
set_tests_properties(cli.plan_parallel PROPERTIES TIMEOUT 300)
# A real single-node Slurm on localhost (tests/app/slurm_cluster.sh): fails, not skips, when it cannot start.
orogen_plan_test(slurm ${CMAKE_CURRENT_SOURCE_DIR}/plan_slurm.sh ${O} ${GEN_DATA})
set_tests_properties(cli.plan_slurm PROPERTIES TIMEOUT 300 RESOURCE_LOCK slurm)
