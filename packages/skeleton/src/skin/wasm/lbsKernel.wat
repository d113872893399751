;; Linear blend skinning with 128-bit SIMD (f32x4), the kernel behind skinLinear (cpuSkinning.ts).
;; Assembled by scripts/build-wasm-skinning.ts twice: as written into lbsKernelRelaxed.wasm.ts (relaxed
;; SIMD's fused multiply-add, one instruction where the CPU has FMA), and with every relaxed_madd a b c
;; lowered to an add of (a · b) and c into lbsKernel.wasm.ts, the
;; fallback for engines without relaxed SIMD. Edit this file, not those.
;;
;; The skin matrices arrive column-major and are first transposed in place, so that a joint's three
;; top rows are three f32x4 (the fourth row of an affine matrix is 0 0 0 1 and is not needed). Per
;; vertex the blended rows R = Σ w_k · rows(T_jk) take 3 multiply-adds per influence; then
;; p' = (R0·p, R1·p, R2·p) with p = (x, y, z, 1), three lane-wise products summed across lanes by
;; shuffles, and for normals n' the same with (nx, ny, nz, 0). Normals are made unit length in a
;; second pass four at a time: sqrt and division are the slow part, and one f32x4.sqrt and f32x4.div
;; serve four vertices.
;;
;; Every vec3 is read and written 16 bytes at a time at a 12-byte stride: the fourth lane of a store
;; lands on the next vertex's x, which the next iteration overwrites, and a load's fourth lane is
;; replaced; the caller leaves 4 spare bytes after each vec3 array. Influences come in groups of 4
;; (one group for 4 influences, two for 8); a group whose weights are all zero is skipped, which
;; changes nothing in the sum and spares the second set of an 8-influence skin that mostly uses 4.
;; A vertex whose weights are all zero gets R = 0 (position at the origin, zero normal), as in the
;; JS loop.
(module
  (memory (export "memory") 1)

  ;; Transposes `joints` 4x4 matrices at byte offset `mat` in place (columns to rows).
  (func $transpose (param $mat i32) (param $joints i32)
    (local $a v128) (local $b v128) (local $c v128) (local $d v128) (local $lo v128) (local $hi v128) (local $lo2 v128) (local $hi2 v128)
    (block $done
      (loop $joint
        (br_if $done (i32.eqz (local.get $joints)))
        (local.set $a (v128.load offset=0 (local.get $mat)))
        (local.set $b (v128.load offset=16 (local.get $mat)))
        (local.set $c (v128.load offset=32 (local.get $mat)))
        (local.set $d (v128.load offset=48 (local.get $mat)))
        ;; lo = a0 b0 a1 b1, hi = a2 b2 a3 b3, lo2 = c0 d0 c1 d1, hi2 = c2 d2 c3 d3
        (local.set $lo (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $a) (local.get $b)))
        (local.set $hi (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $a) (local.get $b)))
        (local.set $lo2 (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $c) (local.get $d)))
        (local.set $hi2 (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $c) (local.get $d)))
        (v128.store offset=0 (local.get $mat) (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $lo) (local.get $lo2)))
        (v128.store offset=16 (local.get $mat) (i8x16.shuffle 8 9 10 11 12 13 14 15 24 25 26 27 28 29 30 31 (local.get $lo) (local.get $lo2)))
        (v128.store offset=32 (local.get $mat) (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $hi) (local.get $hi2)))
        (local.set $mat (i32.add (local.get $mat) (i32.const 64)))
        (local.set $joints (i32.sub (local.get $joints) (i32.const 1)))
        (br $joint))))

  ;; count vertices; groups = influences / 4; jointCount skin matrices. The other arguments are byte
  ;; offsets into memory: mat: 16 f32 per joint, column-major (transposed in place by this call);
  ;; joints: u16 per influence; weights: f32 per influence; pos/nrm: 3 f32 per vertex in;
  ;; outPos/outNrm: 3 f32 per vertex out. nrm = 0 skips normals.
  (func (export "skinLinear")
    (param $count i32) (param $groups i32) (param $mat i32) (param $jointCount i32) (param $joints i32)
    (param $weights i32) (param $pos i32) (param $nrm i32) (param $outPos i32) (param $outNrm i32)
    (local $r0 v128) (local $r1 v128) (local $r2 v128)
    (local $w v128) (local $s v128) (local $m i32) (local $g i32) (local $firstNrm i32) (local $n i32)
    (local $p v128) (local $d0 v128) (local $d1 v128) (local $d2 v128)
    (if (i32.eqz (local.get $count)) (then (return)))
    (call $transpose (local.get $mat) (local.get $jointCount))
    (local.set $firstNrm (local.get $outNrm))
    (local.set $n (local.get $count))
    (loop $vertex
      (local.set $r0 (v128.const i32x4 0 0 0 0))
      (local.set $r1 (v128.const i32x4 0 0 0 0))
      (local.set $r2 (v128.const i32x4 0 0 0 0))
      (local.set $g (local.get $groups))
      (loop $group
        (local.set $w (v128.load (local.get $weights)))
        (if (v128.any_true (local.get $w))
          (then
            (local.set $s (i8x16.shuffle 0 1 2 3 0 1 2 3 0 1 2 3 0 1 2 3 (local.get $w) (local.get $w)))
            (local.set $m (i32.add (local.get $mat) (i32.shl (i32.load16_u offset=0 (local.get $joints)) (i32.const 6))))
            (local.set $r0 (f32x4.relaxed_madd (local.get $s) (v128.load offset=0 (local.get $m)) (local.get $r0)))
            (local.set $r1 (f32x4.relaxed_madd (local.get $s) (v128.load offset=16 (local.get $m)) (local.get $r1)))
            (local.set $r2 (f32x4.relaxed_madd (local.get $s) (v128.load offset=32 (local.get $m)) (local.get $r2)))
            (local.set $s (i8x16.shuffle 4 5 6 7 4 5 6 7 4 5 6 7 4 5 6 7 (local.get $w) (local.get $w)))
            (local.set $m (i32.add (local.get $mat) (i32.shl (i32.load16_u offset=2 (local.get $joints)) (i32.const 6))))
            (local.set $r0 (f32x4.relaxed_madd (local.get $s) (v128.load offset=0 (local.get $m)) (local.get $r0)))
            (local.set $r1 (f32x4.relaxed_madd (local.get $s) (v128.load offset=16 (local.get $m)) (local.get $r1)))
            (local.set $r2 (f32x4.relaxed_madd (local.get $s) (v128.load offset=32 (local.get $m)) (local.get $r2)))
            (local.set $s (i8x16.shuffle 8 9 10 11 8 9 10 11 8 9 10 11 8 9 10 11 (local.get $w) (local.get $w)))
            (local.set $m (i32.add (local.get $mat) (i32.shl (i32.load16_u offset=4 (local.get $joints)) (i32.const 6))))
            (local.set $r0 (f32x4.relaxed_madd (local.get $s) (v128.load offset=0 (local.get $m)) (local.get $r0)))
            (local.set $r1 (f32x4.relaxed_madd (local.get $s) (v128.load offset=16 (local.get $m)) (local.get $r1)))
            (local.set $r2 (f32x4.relaxed_madd (local.get $s) (v128.load offset=32 (local.get $m)) (local.get $r2)))
            (local.set $s (i8x16.shuffle 12 13 14 15 12 13 14 15 12 13 14 15 12 13 14 15 (local.get $w) (local.get $w)))
            (local.set $m (i32.add (local.get $mat) (i32.shl (i32.load16_u offset=6 (local.get $joints)) (i32.const 6))))
            (local.set $r0 (f32x4.relaxed_madd (local.get $s) (v128.load offset=0 (local.get $m)) (local.get $r0)))
            (local.set $r1 (f32x4.relaxed_madd (local.get $s) (v128.load offset=16 (local.get $m)) (local.get $r1)))
            (local.set $r2 (f32x4.relaxed_madd (local.get $s) (v128.load offset=32 (local.get $m)) (local.get $r2)))))
        (local.set $joints (i32.add (local.get $joints) (i32.const 8)))
        (local.set $weights (i32.add (local.get $weights) (i32.const 16)))
        (br_if $group (local.tee $g (i32.sub (local.get $g) (i32.const 1)))))
      ;; p' = R · (x, y, z, 1): d_i = R_i * p lane-wise, then each d_i summed across its lanes
      (v128.store (local.get $outPos)
        (block (result v128)
          (local.set $p (f32x4.replace_lane 3 (v128.load (local.get $pos)) (f32.const 1)))
          (local.set $d0 (f32x4.mul (local.get $r0) (local.get $p)))
          (local.set $d1 (f32x4.mul (local.get $r1) (local.get $p)))
          (local.set $d2 (f32x4.mul (local.get $r2) (local.get $p)))
          ;; s = d0₀+d0₂, d1₀+d1₂, d0₁+d0₃, d1₁+d1₃; d2 = d2₀+d2₂, d2₁+d2₃, …
          (local.set $s (f32x4.add
            (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $d0) (local.get $d1))
            (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $d0) (local.get $d1))))
          (local.set $d2 (f32x4.add (local.get $d2) (i8x16.shuffle 8 9 10 11 12 13 14 15 0 1 2 3 4 5 6 7 (local.get $d2) (local.get $d2))))
          ;; (s₀+s₂, s₁+s₃, d2₀+d2₁, ·)
          (f32x4.add
            (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 16 17 18 19 (local.get $s) (local.get $d2))
            (i8x16.shuffle 8 9 10 11 12 13 14 15 20 21 22 23 20 21 22 23 (local.get $s) (local.get $d2)))))
      (if (local.get $nrm)
        (then
          ;; n' = R · (nx, ny, nz, 0), summed as above (normalized by $normalize after the loop)
          (v128.store (local.get $outNrm)
            (block (result v128)
              (local.set $p (f32x4.replace_lane 3 (v128.load (local.get $nrm)) (f32.const 0)))
              (local.set $d0 (f32x4.mul (local.get $r0) (local.get $p)))
              (local.set $d1 (f32x4.mul (local.get $r1) (local.get $p)))
              (local.set $d2 (f32x4.mul (local.get $r2) (local.get $p)))
              (local.set $s (f32x4.add
                (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $d0) (local.get $d1))
                (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $d0) (local.get $d1))))
              (local.set $d2 (f32x4.add (local.get $d2) (i8x16.shuffle 8 9 10 11 12 13 14 15 0 1 2 3 4 5 6 7 (local.get $d2) (local.get $d2))))
              (f32x4.add
                (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 16 17 18 19 (local.get $s) (local.get $d2))
                (i8x16.shuffle 8 9 10 11 12 13 14 15 20 21 22 23 20 21 22 23 (local.get $s) (local.get $d2)))))
          (local.set $nrm (i32.add (local.get $nrm) (i32.const 12)))
          (local.set $outNrm (i32.add (local.get $outNrm) (i32.const 12)))))
      (local.set $pos (i32.add (local.get $pos) (i32.const 12)))
      (local.set $outPos (i32.add (local.get $outPos) (i32.const 12)))
      (br_if $vertex (local.tee $count (i32.sub (local.get $count) (i32.const 1)))))
    (if (local.get $nrm) (then (call $normalize (local.get $firstNrm) (local.get $n)))))

  ;; Scales `count` vec3 at byte offset `at` to unit length (a zero vector stays zero), four at a time
  ;; so that one f32x4.sqrt and one f32x4.div serve four vertices; the scalar loop takes the rest.
  (func $normalize (param $at i32) (param $count i32)
    (local $v0 v128) (local $v1 v128) (local $v2 v128) (local $q0 v128) (local $q1 v128) (local $q2 v128)
    (local $len2 v128) (local $inv v128) (local $l f32)
    (block $done
      (loop $four
        (br_if $done (i32.lt_u (local.get $count) (i32.const 4)))
        ;; v0 = x0 y0 z0 x1, v1 = y1 z1 x2 y2, v2 = z2 x3 y3 z3
        (local.set $v0 (v128.load offset=0 (local.get $at)))
        (local.set $v1 (v128.load offset=16 (local.get $at)))
        (local.set $v2 (v128.load offset=32 (local.get $at)))
        (local.set $q0 (f32x4.mul (local.get $v0) (local.get $v0)))
        (local.set $q1 (f32x4.mul (local.get $v1) (local.get $v1)))
        (local.set $q2 (f32x4.mul (local.get $v2) (local.get $v2)))
        ;; len2 = (x², y², z² of vertices 0..3 gathered lane by lane) summed
        (local.set $len2
          (f32x4.add
            (f32x4.add
              (i8x16.shuffle 0 1 2 3 4 5 6 7 8 9 10 11 20 21 22 23
                (i8x16.shuffle 0 1 2 3 12 13 14 15 24 25 26 27 0 1 2 3 (local.get $q0) (local.get $q1))
                (local.get $q2))
              (i8x16.shuffle 0 1 2 3 4 5 6 7 8 9 10 11 24 25 26 27
                (i8x16.shuffle 4 5 6 7 16 17 18 19 28 29 30 31 0 1 2 3 (local.get $q0) (local.get $q1))
                (local.get $q2)))
            (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 28 29 30 31
              (i8x16.shuffle 8 9 10 11 20 21 22 23 0 1 2 3 0 1 2 3 (local.get $q0) (local.get $q1))
              (local.get $q2))))
        ;; inv = len2 > 0 ? 1 / sqrt(len2) : 0
        (local.set $inv
          (v128.and
            (f32x4.div (v128.const f32x4 1 1 1 1) (f32x4.sqrt (local.get $len2)))
            (f32x4.gt (local.get $len2) (v128.const f32x4 0 0 0 0))))
        (v128.store offset=0 (local.get $at)
          (f32x4.mul (local.get $v0) (i8x16.shuffle 0 1 2 3 0 1 2 3 0 1 2 3 4 5 6 7 (local.get $inv) (local.get $inv))))
        (v128.store offset=16 (local.get $at)
          (f32x4.mul (local.get $v1) (i8x16.shuffle 4 5 6 7 4 5 6 7 8 9 10 11 8 9 10 11 (local.get $inv) (local.get $inv))))
        (v128.store offset=32 (local.get $at)
          (f32x4.mul (local.get $v2) (i8x16.shuffle 8 9 10 11 12 13 14 15 12 13 14 15 12 13 14 15 (local.get $inv) (local.get $inv))))
        (local.set $at (i32.add (local.get $at) (i32.const 48)))
        (local.set $count (i32.sub (local.get $count) (i32.const 4)))
        (br $four)))
    (block $end
      (loop $one
        (br_if $end (i32.eqz (local.get $count)))
        (local.set $l
          (f32.add
            (f32.add
              (f32.mul (f32.load offset=0 (local.get $at)) (f32.load offset=0 (local.get $at)))
              (f32.mul (f32.load offset=4 (local.get $at)) (f32.load offset=4 (local.get $at))))
            (f32.mul (f32.load offset=8 (local.get $at)) (f32.load offset=8 (local.get $at)))))
        (local.set $l (select (f32.div (f32.const 1) (f32.sqrt (local.get $l))) (f32.const 0) (f32.gt (local.get $l) (f32.const 0))))
        (f32.store offset=0 (local.get $at) (f32.mul (f32.load offset=0 (local.get $at)) (local.get $l)))
        (f32.store offset=4 (local.get $at) (f32.mul (f32.load offset=4 (local.get $at)) (local.get $l)))
        (f32.store offset=8 (local.get $at) (f32.mul (f32.load offset=8 (local.get $at)) (local.get $l)))
        (local.set $at (i32.add (local.get $at) (i32.const 12)))
        (local.set $count (i32.sub (local.get $count) (i32.const 1)))
        (br $one)))))
