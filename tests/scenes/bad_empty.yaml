# Malformed scene for tests/test_scene.c: a file with nothing but this comment
