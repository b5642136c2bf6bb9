format: pipetool/scene-1
name: room_0085
cell: 0.1
room: [9.8, 9.8, 3.2]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 3.2]
- kind: column
  min: [0.0, 9.4, 0.0]
  max: [0.4, 9.8, 3.2]
- kind: column
  min: [0.0, 4.5, 0.0]
  max: [0.4, 4.9, 3.2]
- kind: column
  min: [9.4, 0.0, 0.0]
  max: [9.8, 0.4, 3.2]
- kind: column
  min: [9.4, 9.4, 0.0]
  max: [9.8, 9.8, 3.2]
- kind: column
  min: [9.4, 4.5, 0.0]
  max: [9.8, 4.9, 3.2]
- kind: column
  min: [5.0, 0.0, 0.0]
  max: [5.4, 0.4, 3.2]
- kind: column
  min: [5.0, 9.4, 0.0]
  max: [5.4, 9.8, 3.2]
- kind: beam
  min: [0.0, 0.0, 2.5]
  max: [9.8, 0.4, 3.2]
  role: main
- kind: beam
  min: [0.0, 9.4, 2.5]
  max: [9.8, 9.8, 3.2]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.5]
  max: [0.4, 9.8, 3.2]
  role: main
- kind: beam
  min: [9.4, 0.0, 2.5]
  max: [9.8, 9.8, 3.2]
  role: main
- kind: beam
  min: [5.0, 0.0, 2.5]
  max: [5.4, 9.8, 3.2]
  role: main
- kind: beam
  min: [0.0, 4.5, 2.5]
  max: [9.8, 4.9, 3.2]
  role: main
- kind: beam
  min: [2.0, 0.0, 2.7]
  max: [2.3, 9.8, 3.2]
  role: secondary
- kind: beam
  min: [4.7, 0.0, 2.7]
  max: [5.0, 9.8, 3.2]
  role: secondary
- kind: beam
  min: [7.8, 0.0, 2.7]
  max: [8.1, 9.8, 3.2]
  role: secondary
pipes:
- id: p1
  start: [9.8, 2.55, 0.25]
  end: [0.0, 9.35, 1.95]
  diameter: 0.1
