format: pipetool/scene-1
name: room_0010
cell: 0.1
room: [9.9, 8.6, 3.8]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.7, 0.7, 3.8]
- kind: column
  min: [0.0, 7.9, 0.0]
  max: [0.7, 8.6, 3.8]
- kind: column
  min: [0.0, 3.6, 0.0]
  max: [0.7, 4.3, 3.8]
- kind: column
  min: [9.2, 0.0, 0.0]
  max: [9.9, 0.7, 3.8]
- kind: column
  min: [9.2, 7.9, 0.0]
  max: [9.9, 8.6, 3.8]
- kind: column
  min: [9.2, 3.6, 0.0]
  max: [9.9, 4.3, 3.8]
- kind: column
  min: [4.8, 0.0, 0.0]
  max: [5.5, 0.7, 3.8]
- kind: column
  min: [4.8, 7.9, 0.0]
  max: [5.5, 8.6, 3.8]
- kind: beam
  min: [0.0, 0.0, 3.0]
  max: [9.9, 0.3, 3.8]
  role: main
- kind: beam
  min: [0.0, 8.3, 3.0]
  max: [9.9, 8.6, 3.8]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.0]
  max: [0.3, 8.6, 3.8]
  role: main
- kind: beam
  min: [9.6, 0.0, 3.0]
  max: [9.9, 8.6, 3.8]
  role: main
- kind: beam
  min: [5.0, 0.0, 3.0]
  max: [5.3, 8.6, 3.8]
  role: main
- kind: beam
  min: [0.0, 3.8, 3.0]
  max: [9.9, 4.1, 3.8]
  role: main
- kind: beam
  min: [2.8, 0.0, 3.3]
  max: [3.0, 8.6, 3.8]
  role: secondary
- kind: beam
  min: [5.1, 0.0, 3.3]
  max: [5.3, 8.6, 3.8]
  role: secondary
- kind: beam
  min: [8.4, 0.0, 3.3]
  max: [8.6, 8.6, 3.8]
  role: secondary
pipes:
- id: p1
  start: [9.9, 5.25, 1.95]
  end: [2.35, 0.0, 0.35]
  diameter: 0.1
