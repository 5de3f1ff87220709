// The simd128 build (the default where the browser has 128-bit SIMD) against the native CLI.
import { testBuild } from './wasm-build';

testBuild('web/wasm/pkg/rototaxis_core_bg.wasm', true);
