format: pipetool/scene-1
name: room_0068
cell: 0.1
room: [7.8, 7.1, 3.4]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 3.4]
- kind: column
  min: [0.0, 6.7, 0.0]
  max: [0.4, 7.1, 3.4]
- kind: column
  min: [0.0, 3.8, 0.0]
  max: [0.4, 4.2, 3.4]
- kind: column
  min: [7.4, 0.0, 0.0]
  max: [7.8, 0.4, 3.4]
- kind: column
  min: [7.4, 6.7, 0.0]
  max: [7.8, 7.1, 3.4]
- kind: column
  min: [7.4, 3.8, 0.0]
  max: [7.8, 4.2, 3.4]
- kind: column
  min: [3.8, 0.0, 0.0]
  max: [4.2, 0.4, 3.4]
- kind: column
  min: [3.8, 6.7, 0.0]
  max: [4.2, 7.1, 3.4]
- kind: column
  min: [3.8, 3.8, 0.0]
  max: [4.2, 4.2, 3.4]
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [7.8, 0.4, 3.4]
  role: main
- kind: beam
  min: [0.0, 6.7, 2.7]
  max: [7.8, 7.1, 3.4]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [0.4, 7.1, 3.4]
  role: main
- kind: beam
  min: [7.4, 0.0, 2.7]
  max: [7.8, 7.1, 3.4]
  role: main
- kind: beam
  min: [3.8, 0.0, 2.7]
  max: [4.2, 7.1, 3.4]
  role: main
- kind: beam
  min: [0.0, 3.8, 2.7]
  max: [7.8, 4.2, 3.4]
  role: main
- kind: beam
  min: [0.0, 2.0, 3.1]
  max: [7.8, 2.2, 3.4]
  role: secondary
- kind: beam
  min: [0.0, 5.1, 3.1]
  max: [7.8, 5.3, 3.4]
  role: secondary
pipes:
- id: p1
  start: [7.8, 5.55, 1.15]
  end: [6.35, 7.1, 2.15]
  diameter: 0.1
