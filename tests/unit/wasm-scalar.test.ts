// The scalar build (for browsers without 128-bit SIMD) against the native CLI: the same bits.
import { testBuild } from './wasm-build';

testBuild('web/wasm/pkg/rototaxis_core_scalar_bg.wasm', false);
