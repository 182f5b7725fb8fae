# The window program and the starter on macOS and Windows, as students build them: build asst4
# (macOS's own GLUT; freeglut from vcpkg on Windows), then replay in the window (asst4 --script)
# the public checks that a script checks by itself (scripts/replay-checks.sh), and one script
# that writes its state and final frame. Written for GitHub-hosted runners; it has not run on this
# project's own machine (docs/building.md).
name: desktop
on: [push, pull_request]

jobs:
  macos:
    runs-on: macos-14
    steps:
      - uses: actions/checkout@v4
      - name: Dependencies (Homebrew; GLUT and OpenGL are macOS's own)
        run: brew install cmake glew libpng nlohmann-json cli11
      - name: Build the window program
        run: |
          cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DASST4_HEADLESS=OFF -DBUILD_TESTING=OFF
          cmake --build build --target asst4 asst4-compare -j3
      - name: Replay the checks in the window
        run: |
          scripts/replay-checks.sh build/asst4 grading/checks/public
          printf 'key p\nclick left 512 5\nstate after.json\n' >s.txt
          build/asst4 --size 1024x512 --script s.txt --state-out final.json --screenshot final.png
          test -s final.json && test -s final.png && test -s after.json

  windows:
    runs-on: windows-2022
    steps:
      - uses: actions/checkout@v4
      - name: Dependencies (vcpkg)
        run: vcpkg install freeglut glew libpng nlohmann-json cli11 --triplet x64-windows
      - name: Build the window program (MSVC)
        run: |
          cmake -S . -B build -DASST4_HEADLESS=OFF -DBUILD_TESTING=OFF -DCMAKE_TOOLCHAIN_FILE="$env:VCPKG_INSTALLATION_ROOT/scripts/buildsystems/vcpkg.cmake"
          cmake --build build --config Release --target asst4 asst4-compare
      - name: Replay the checks in the window (Mesa's software OpenGL)
        shell: bash
        run: |
          # The runner has no GPU driver: Mesa's opengl32.dll beside the program gives OpenGL 3.3+ (llvmpipe).
          curl -sSL -o mesa.7z https://github.com/pal1000/mesa-dist-win/releases/download/23.1.9/mesa3d-23.1.9-release-msvc.7z
          7z x -omesa mesa.7z >/dev/null
          cp mesa/x64/opengl32.dll mesa/x64/libgallium_wgl.dll build/Release/ 2>/dev/null || cp mesa/x64/*.dll build/Release/
          scripts/replay-checks.sh build/Release/asst4.exe grading/checks/public
          printf 'key p\nclick left 512 5\nstate after.json\n' >s.txt
          build/Release/asst4.exe --size 1024x512 --script s.txt --state-out final.json --screenshot final.png
          test -s final.json && test -s final.png && test -s after.json
