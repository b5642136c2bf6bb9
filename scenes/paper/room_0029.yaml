format: pipetool/scene-1
name: room_0029
cell: 0.1
room: [5.6, 7.4, 3.9]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.7, 0.7, 3.9]
- kind: column
  min: [0.0, 6.7, 0.0]
  max: [0.7, 7.4, 3.9]
- kind: column
  min: [0.0, 3.9, 0.0]
  max: [0.7, 4.6, 3.9]
- kind: column
  min: [4.9, 0.0, 0.0]
  max: [5.6, 0.7, 3.9]
- kind: column
  min: [4.9, 6.7, 0.0]
  max: [5.6, 7.4, 3.9]
- kind: column
  min: [4.9, 3.9, 0.0]
  max: [5.6, 4.6, 3.9]
- kind: beam
  min: [0.0, 0.0, 3.2]
  max: [5.6, 0.4, 3.9]
  role: main
- kind: beam
  min: [0.0, 7.0, 3.2]
  max: [5.6, 7.4, 3.9]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.2]
  max: [0.4, 7.4, 3.9]
  role: main
- kind: beam
  min: [5.2, 0.0, 3.2]
  max: [5.6, 7.4, 3.9]
  role: main
- kind: beam
  min: [0.0, 4.0, 3.2]
  max: [5.6, 4.4, 3.9]
  role: main
- kind: beam
  min: [2.8, 0.0, 3.4]
  max: [3.0, 7.4, 3.9]
  role: secondary
pipes:
- id: p1
  start: [1.55, 0.0, 0.25]
  end: [0.0, 1.75, 2.45]
  diameter: 0.1
