# tests of tools: added as the library lands.
