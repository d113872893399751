;; Linear blend skinning with 128-bit SIMD (f32x4), the kernel behind skinLinear (cpuSkinning.ts).
;; Assembled by scripts/build-wasm-skinning.ts into lbsKernel.wasm.ts; edit this file, not that one.
;;
;; Per vertex the blended matrix M = Σ w_k · T_jk is accumulated as its four columns, one f32x4 each
;; (lane 3 of a column is carried along and ignored), then p' = M · (x, y, z, 1) and, for normals,
;; n' = M3x3 · n. The normals are made unit length afterwards in a second pass, four at a time: sqrt
;; and division are the slow part, and one f32x4.sqrt and f32x4.div serve four vertices.
;; Each vec3 is written as a 16-byte store at a 12-byte stride: the fourth lane lands on the next
;; vertex's x, which the next iteration overwrites; the caller leaves 4 spare bytes after each output
;; array. Influences come in groups of 4 (one group for 4 influences, two for 8); a group whose
;; weights are all zero is skipped, which changes nothing in the sum and spares the second set of an
;; 8-influence skin that mostly uses 4. A vertex whose weights are all zero gets M = 0 (position at
;; the origin, zero normal), as in the JS loop.
(module
  (memory (export "memory") 1)

  ;; count vertices; groups = influences / 4. All other arguments are byte offsets into memory:
  ;; mat: 16 f32 per joint, column-major; joints: u16 per influence; weights: f32 per influence;
  ;; pos/nrm: 3 f32 per vertex in; outPos/outNrm: 3 f32 per vertex out. nrm = 0 skips normals.
  (func (export "skinLinear")
    (param $count i32) (param $groups i32) (param $mat i32) (param $joints i32) (param $weights i32)
    (param $pos i32) (param $nrm i32) (param $outPos i32) (param $outNrm i32)
    (local $c0 v128) (local $c1 v128) (local $c2 v128) (local $c3 v128)
    (local $w v128) (local $s v128) (local $m i32) (local $g i32) (local $firstNrm i32) (local $n i32)
    (if (i32.eqz (local.get $count)) (then (return)))
    (local.set $firstNrm (local.get $outNrm))
    (local.set $n (local.get $count))
    (loop $vertex
      (local.set $c0 (v128.const i32x4 0 0 0 0))
      (local.set $c1 (v128.const i32x4 0 0 0 0))
      (local.set $c2 (v128.const i32x4 0 0 0 0))
      (local.set $c3 (v128.const i32x4 0 0 0 0))
      (local.set $g (local.get $groups))
      (loop $group
        (local.set $w (v128.load (local.get $weights)))
        (if (v128.any_true (local.get $w))
          (then
            ;; influence 0
            (local.set $s (i8x16.shuffle 0 1 2 3 0 1 2 3 0 1 2 3 0 1 2 3 (local.get $w) (local.get $w)))
            (local.set $m (i32.add (local.get $mat) (i32.shl (i32.load16_u offset=0 (local.get $joints)) (i32.const 6))))
            (local.set $c0 (f32x4.add (local.get $c0) (f32x4.mul (local.get $s) (v128.load offset=0 (local.get $m)))))
            (local.set $c1 (f32x4.add (local.get $c1) (f32x4.mul (local.get $s) (v128.load offset=16 (local.get $m)))))
            (local.set $c2 (f32x4.add (local.get $c2) (f32x4.mul (local.get $s) (v128.load offset=32 (local.get $m)))))
            (local.set $c3 (f32x4.add (local.get $c3) (f32x4.mul (local.get $s) (v128.load offset=48 (local.get $m)))))
            ;; influence 1
            (local.set $s (i8x16.shuffle 4 5 6 7 4 5 6 7 4 5 6 7 4 5 6 7 (local.get $w) (local.get $w)))
            (local.set $m (i32.add (local.get $mat) (i32.shl (i32.load16_u offset=2 (local.get $joints)) (i32.const 6))))
            (local.set $c0 (f32x4.add (local.get $c0) (f32x4.mul (local.get $s) (v128.load offset=0 (local.get $m)))))
            (local.set $c1 (f32x4.add (local.get $c1) (f32x4.mul (local.get $s) (v128.load offset=16 (local.get $m)))))
            (local.set $c2 (f32x4.add (local.get $c2) (f32x4.mul (local.get $s) (v128.load offset=32 (local.get $m)))))
            (local.set $c3 (f32x4.add (local.get $c3) (f32x4.mul (local.get $s) (v128.load offset=48 (local.get $m)))))
            ;; influence 2
            (local.set $s (i8x16.shuffle 8 9 10 11 8 9 10 11 8 9 10 11 8 9 10 11 (local.get $w) (local.get $w)))
            (local.set $m (i32.add (local.get $mat) (i32.shl (i32.load16_u offset=4 (local.get $joints)) (i32.const 6))))
            (local.set $c0 (f32x4.add (local.get $c0) (f32x4.mul (local.get $s) (v128.load offset=0 (local.get $m)))))
            (local.set $c1 (f32x4.add (local.get $c1) (f32x4.mul (local.get $s) (v128.load offset=16 (local.get $m)))))
            (local.set $c2 (f32x4.add (local.get $c2) (f32x4.mul (local.get $s) (v128.load offset=32 (local.get $m)))))
            (local.set $c3 (f32x4.add (local.get $c3) (f32x4.mul (local.get $s) (v128.load offset=48 (local.get $m)))))
            ;; influence 3
            (local.set $s (i8x16.shuffle 12 13 14 15 12 13 14 15 12 13 14 15 12 13 14 15 (local.get $w) (local.get $w)))
            (local.set $m (i32.add (local.get $mat) (i32.shl (i32.load16_u offset=6 (local.get $joints)) (i32.const 6))))
            (local.set $c0 (f32x4.add (local.get $c0) (f32x4.mul (local.get $s) (v128.load offset=0 (local.get $m)))))
            (local.set $c1 (f32x4.add (local.get $c1) (f32x4.mul (local.get $s) (v128.load offset=16 (local.get $m)))))
            (local.set $c2 (f32x4.add (local.get $c2) (f32x4.mul (local.get $s) (v128.load offset=32 (local.get $m)))))
            (local.set $c3 (f32x4.add (local.get $c3) (f32x4.mul (local.get $s) (v128.load offset=48 (local.get $m)))))))
        (local.set $joints (i32.add (local.get $joints) (i32.const 8)))
        (local.set $weights (i32.add (local.get $weights) (i32.const 16)))
        (br_if $group (local.tee $g (i32.sub (local.get $g) (i32.const 1)))))

      ;; p' = c0·x + c1·y + c2·z + c3
      (v128.store (local.get $outPos)
        (f32x4.add
          (f32x4.add
            (f32x4.mul (local.get $c0) (f32x4.splat (f32.load offset=0 (local.get $pos))))
            (f32x4.mul (local.get $c1) (f32x4.splat (f32.load offset=4 (local.get $pos)))))
          (f32x4.add
            (f32x4.mul (local.get $c2) (f32x4.splat (f32.load offset=8 (local.get $pos))))
            (local.get $c3))))

      (if (local.get $nrm)
        (then
          ;; n' = c0·nx + c1·ny + c2·nz (normalized by $normalize below)
          (v128.store (local.get $outNrm)
            (f32x4.add
              (f32x4.add
                (f32x4.mul (local.get $c0) (f32x4.splat (f32.load offset=0 (local.get $nrm))))
                (f32x4.mul (local.get $c1) (f32x4.splat (f32.load offset=4 (local.get $nrm)))))
              (f32x4.mul (local.get $c2) (f32x4.splat (f32.load offset=8 (local.get $nrm))))))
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
