# cmake -DIN=<file> -DOUT=<cpp> -DNAME=<symbol> -P EmbedFile.cmake : embeds a text file (UTF-8) as a C string.
file(READ "${IN}" content HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${content}")
file(WRITE "${OUT}" "// Generated from ${IN}; do not edit.\nnamespace lemmm::server {\nstatic const unsigned char kData[] = {${bytes} 0x00};\nextern const char* const ${NAME} = reinterpret_cast<const char*>(kData);\n}\n")
