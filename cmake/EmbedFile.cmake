# cmake -DIN=<file> -DOUT=<cpp> -DNAME=<symbol> -P EmbedFile.cmake : embeds a text file as a C string.
file(READ "${IN}" content HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${content}")
file(WRITE "${OUT}" "// Generated from ${IN}; do not edit.\nnamespace lemmm::server {\nstatic const char kData[] = {${bytes} 0x00};\nextern const char* const ${NAME} = kData;\n}\n")
